// Dataset configs (scenarios/datasets/*.yaml, `doorsim dataset --config`):
// scenarios::load_dataset_config on the bytes as a file.
#include "doorsim/scenarios/dataset.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "dataset.yaml");
  doorsim::fuzz::expect_only_input_errors([&] { (void)doorsim::scenarios::load_dataset_config(file); });
  return 0;
}
