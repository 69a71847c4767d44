// Sensor profiles (sim/profiles/*.yaml, a suite's `sensor: FILE.yaml`): sim::load_sensor_profile on
// the bytes as a file.
#include "doorsim/sim/sensor_profile.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "profile.yaml");
  doorsim::fuzz::expect_only_input_errors([&] { (void)doorsim::sim::load_sensor_profile(file.string()); });
  return 0;
}
