// Detector parameters (a suite's `detector: FILE.yaml`, `detect --params`):
// perception::load_detector_params on the bytes as a file, then a detector made from them.
#include "doorsim/perception/detector_params.h"
#include "doorsim/perception/handle_detector.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "detector.yaml");
  doorsim::fuzz::expect_only_input_errors([&] {
    const doorsim::perception::DetectorParams params = doorsim::perception::load_detector_params(file);
    const doorsim::perception::HandleDetector detector(params);
    (void)detector;
  });
  return 0;
}
