// doorsim sensor-check: the sensor model measured against the published figures.
#include <fmt/format.h>

#include <iostream>

#include "commands.h"
#include "doorsim/sim/sensor_check.h"

namespace doorsim::tools {

void add_sensor_check_command(CLI::App& app, Runner& run) {
  auto sensor = std::make_shared<std::string>("xtion");
  auto seed = std::make_shared<std::uint64_t>(1);
  CLI::App* cmd = app.add_subcommand(
      "sensor-check",
      "Render calibration scenes through a sensor profile and print measured vs published values "
      "(exit 1 when a check is out of tolerance)");
  cmd->add_option("--sensor", *sensor, "Sensor profile: xtion, kinect_v1, ideal, or a profile YAML")
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "Sensor noise seed")->capture_default_str();
  cmd->callback([&run, sensor, seed] {
    run = [sensor, seed] {
      const sim::SensorProfile profile = sim::load_sensor_profile(*sensor);
      const auto rows = sim::run_sensor_check(profile, *seed);
      std::cout << fmt::format("sensor profile '{}', seed {}\n\n", profile.name, *seed);
      std::cout << fmt::format("| {:<56} | {:>10} | {:>10} | {:<32} | {:<4} |\n", "check", "published", "measured",
                               "tolerance", "ok");
      std::cout << fmt::format("|{:-<58}|{:->12}|{:->12}|{:-<34}|{:-<6}|\n", "", "", "", "", "");
      int failed = 0;
      for (const auto& r : rows) {
        failed += r.pass ? 0 : 1;
        std::cout << fmt::format("| {:<56} | {:>7.2f} {:<2} | {:>7.2f} {:<2} | {:<32} | {:<4} |\n", r.check, r.expected,
                                 r.unit, r.measured, r.unit, r.tolerance, r.pass ? "yes" : "NO");
      }
      std::cout << fmt::format("\n{} of {} checks within tolerance\n", rows.size() - failed, rows.size());
      return failed == 0 ? 0 : 1;
    };
  });
}

}  // namespace doorsim::tools
