#pragma once
// Real clouds: reading any PCD that PCL reads (organized or not, XYZ or XYZRGB(A), NaNs
// anywhere) and estimating the camera pose from the floor when the robot's joints are unknown.
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "doorsim/perception/handle_detector.h"

namespace doorsim::perception {

struct LoadedCloud {
  std::shared_ptr<CloudC> cloud_C;  ///< XYZRGBA (colour 0 when the file has none)
  bool organized = false;
  bool has_colour = false;
  std::vector<std::string> fields;
};

/// Reads a PCD file. A missing, unreadable, truncated or corrupted file, a header without x y z,
/// or a point count that disagrees with width × height is an InputError naming the file.
LoadedCloud load_pcd(const std::filesystem::path& file);

/// Estimates X_BC from the floor seen in the cloud: the largest plane facing the camera from
/// below defines B's z axis and the camera's height; B's x axis is the viewing direction on the
/// floor. An InputError (naming `source`) when no floor plane can be found.
Eigen::Isometry3d auto_level(const CloudC& cloud_C, const std::string& source);

}  // namespace doorsim::perception
