// Trained model files (`train --save-best`, one configuration each): ensemble::TrainedModel::load on
// the bytes as a plain cv::FileStorage YAML file (the .yml.gz files are the same text gzipped).
#include "doorsim/ensemble/model_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "model.yml");
  doorsim::fuzz::expect_only_input_errors([&] { (void)doorsim::ensemble::TrainedModel::load(file); });
  return 0;
}
