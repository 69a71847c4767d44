#pragma once
// Depth images as most robots record them: a 16-bit depth PNG (0 = no return, metres = value ×
// depth scale) and the camera's pinhole intrinsics, turned into the organized cloud in frame C the
// detector takes (NaN for no return, is_dense = false), optionally coloured from an RGB image.
#include <filesystem>
#include <optional>
#include <string>

#include "doorsim/perception/cloud_io.h"
#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::perception {

/// Intrinsics from `text`: either four numbers "fx fy cx cy" (px; the image size is then taken
/// from the depth image: width/height 0 here) or a YAML file, ROS camera_info style
/// (`image_width`, `image_height`, `camera_matrix: {rows: 3, cols: 3, data: [fx 0 cx 0 fy cy 0 0 1]}`)
/// or a sensor_msgs/CameraInfo dump (`width`, `height`, `K: [9 numbers]`). Other keys (distortion,
/// projection, ...) are ignored. A bad file, key or value is an InputError naming it.
robot_model::CameraIntrinsics parse_intrinsics(const std::string& text);

/// Reads a 16-bit single-channel depth PNG and back-projects it through `intrinsics` (size 0 =
/// take the PNG's; otherwise it must match). `rgb` (optional, 8-bit colour or grey of the same
/// size) colours the points. An 8-bit, colour, unreadable or truncated PNG, a size mismatch,
/// non-positive focal lengths, a principal point outside the image or a depth scale outside
/// (0, 1] m per unit is an InputError naming the file, the key and the value.
LoadedCloud load_depth_image(const std::filesystem::path& depth_png, robot_model::CameraIntrinsics intrinsics,
                             double depth_scale = 0.001, const std::optional<std::filesystem::path>& rgb = std::nullopt,
                             const std::string& intrinsics_source = "--intrinsics",
                             robot_model::CameraIntrinsics* used = nullptr);

}  // namespace doorsim::perception
