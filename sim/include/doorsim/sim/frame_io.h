#pragma once
// Writing a Frame to a folder, each file atomically:
//   cloud.pcd   organized 640×480 XYZRGBA cloud in C (binary PCD; NaN = no return)
//   depth.png   16-bit depth along the optical axis in mm; 0 = no return
//   labels.png  8-bit scenes::SemanticClass per pixel (ideal); 0 = nothing hit
//   dropout.png 8-bit sim::Dropout per pixel: 0 return, 1 no hit, 2 range, 3 grazing, 4 thin,
//               5 projector shadow, 6 specular, 7 edge jitter
//   rgb.png     8-bit colour (only when rendered)
//   truth.json  camera, poses, joints and per-handle truth (schema: README.md)
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "doorsim/sim/frame.h"

namespace doorsim::sim {

/// The truth.json document of a frame.
nlohmann::json truth_json(const Frame& frame);

/// Writes the files above into `dir` (created if missing).
void write_frame(const std::filesystem::path& dir, const Frame& frame);

/// Depth image in the OpenNI PNG convention: CV_16UC1 millimetres, 0 = no return.
cv::Mat depth_to_mm16(const cv::Mat& depth_m);

}  // namespace doorsim::sim
