// Pixels of parts too thin to carry the projected pattern (stage 2 of the sensor model).
#pragma once

#include <opencv2/core.hpp>

namespace doorsim::sim {

// A pixel of geom g is kept if some k×k window containing it lies entirely on g (a morphological
// opening per geom). Writes 1 into `thin` (CV_8UC1) for the pixels of a geom (id ≥ 0) that are not
// kept, 0 elsewhere. `scratch` is reused between calls. Runs in O(pixels) whatever k: horizontal
// runs of one id, then vertical runs of whole horizontal windows, then one k×k dilation.
void thin_parts(const cv::Mat& geom_id, int k, cv::Mat& scratch, cv::Mat& thin);

}  // namespace doorsim::sim
