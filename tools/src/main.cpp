// doorsim: headless simulated-robot test harness for door-handle perception.
#include <pcl/console/print.h>
#include <malloc.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"
#include "doorsim/core/input_error.h"

int main(int argc, char** argv) {
  // Every view allocates and frees tens of MB of frame buffers (clouds, depth, labels, projector
  // renders). By default glibc hands such blocks back to the kernel (mmap, heap trimming) and
  // faults them in again, zeroed, on the next view: perf showed page faults and memset at 25–30%
  // of a `doorsim run`. Keeping them in the heap: 14–16 → 20–23 views/s on one thread.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{
      "doorsim: renders MuJoCo door scenes from REEM's head camera, for door-handle perception "
      "tests.\nRun `doorsim SUBCOMMAND --help` for each subcommand."};
  app.set_version_flag("--version", std::string("doorsim ") + DOORSIM_VERSION);
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log progress details to stderr");
  doorsim::tools::Runner run;
  doorsim::tools::add_demo_command(app, run);
  doorsim::tools::add_scenes_command(app, run);
  doorsim::tools::add_render_command(app, run);
  doorsim::tools::add_sensor_check_command(app, run);
  doorsim::tools::add_sensor_compare_command(app, run);
  doorsim::tools::add_detect_command(app, run);
  doorsim::tools::add_evaluate_command(app, run);
  doorsim::tools::add_dataset_command(app, run);
  doorsim::tools::add_train_command(app, run);
  doorsim::tools::add_ensemble_command(app, run);
  doorsim::tools::add_classify_command(app, run);
  doorsim::tools::add_run_command(app, run);
  doorsim::tools::add_compare_command(app, run);
  doorsim::tools::add_history_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "doorsim: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  // PCL reports degenerate RANSAC samples and the like on stderr; doorsim says what matters itself.
  pcl::console::setVerbosityLevel(verbose ? pcl::console::L_WARN : pcl::console::L_ALWAYS);
  spdlog::set_pattern("doorsim: %v");
  try {
    return run ? run() : 0;
  } catch (const doorsim::InputError& e) {
    std::cerr << "doorsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "doorsim: internal error: " << e.what() << "\n";
    return 3;
  }
}
