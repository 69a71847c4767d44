#pragma once
// Writing a Detection: candidates.json, overlay.png and one shadow image per candidate.
//
// candidates.json (format doorsim.candidates/1): the camera pose X_BC used, the door plane in B,
// notes on skipped stages, stage times, and per candidate its kind (solid/specular), grasp point
// p_BG (m, in B), side (left/right/unknown as seen from the robot), pixel box [x, y, w, h] in the
// input image, point or pixel count, height above the door plane, extent, and image file names.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "doorsim/perception/handle_detector.h"

namespace doorsim::perception {

nlohmann::json detection_json(const Detection& detection, const Eigen::Isometry3d& X_BC);

/// How to draw one candidate instead of the default colours (e.g. by its classification).
struct CandidateMark {
  cv::Scalar colour_bgr;
  std::string text;  ///< after "#N side"
};

/// The input image with the candidates boxed: solid green, specular orange, a letter for the side
/// (L, R, ?) — or as `marks` says, one per candidate. The image is the cloud's colour when it has
/// any, else its depth colour-mapped.
cv::Mat overlay_image(const CloudC& cloud_C, const Detection& detection, bool has_colour,
                      const std::vector<CandidateMark>* marks = nullptr);

/// Writes candidates.json (with `extra` merged into it), overlay.png (organized clouds) and
/// shadow_NN.png (+ height_NN.png, hole_NN.png when made) into `dir`, atomically.
void write_detection(const std::filesystem::path& dir, const CloudC& cloud_C, const Detection& detection,
                     const Eigen::Isometry3d& X_BC, bool has_colour, const nlohmann::json& extra = {},
                     const std::vector<CandidateMark>* marks = nullptr);

}  // namespace doorsim::perception
