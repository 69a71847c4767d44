// Suites (scenarios/suites/*.yaml): scenarios::load_suite on the bytes as a file in a folder of its
// own (so `detector:` and scene-file paths resolve beside it), then the views it expands to.
#include "doorsim/scenarios/suite.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "suite.yaml");
  doorsim::fuzz::expect_only_input_errors([&] {
    const doorsim::scenarios::SuiteSpec suite = doorsim::scenarios::load_suite(file);
    (void)doorsim::scenarios::expand_views(suite);
  });
  return 0;
}
