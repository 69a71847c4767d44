#pragma once
// The measured size of the candidate behind a shadow image, for an ensemble that stacks it
// (`size_inputs`): looked up where doorsim wrote the image — the candidates.json beside a
// `doorsim detect` output's shadow_NN.png, or the manifest.csv of a `doorsim dataset` folder.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace doorsim::scenarios {

/// N×kSizeInputs CV_32F, one row per image (ensemble::size_inputs_row). An image found in
/// neither place is an InputError naming it.
cv::Mat candidate_sizes(const std::vector<std::string>& images);

}  // namespace doorsim::scenarios
