#pragma once
// A folder of recorded depth frames, as `detect --frames` and `evaluate --frames` read it: either
// frame folders DIR/NAME/depth.png (as `render` and `demo` write them; an rgb.png beside it
// colours the cloud, a camera_info.yaml beside it gives the intrinsics) or else depth images
// DIR/NAME.png. Frames are named by the folder or the image's stem, in name order.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/perception/cloud_io.h"
#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::perception {

struct DepthFrameFiles {
  std::string name;
  std::filesystem::path depth, rgb, camera_info;  ///< rgb and camera_info empty when absent
};

/// The frames in `dir`; no folder or no frame in it is an InputError naming `option`.
std::vector<DepthFrameFiles> list_depth_frames(const std::filesystem::path& dir, const std::string& option = "--frames");

/// Reads one frame: the intrinsics given (`K_given`), else its camera_info.yaml (else an
/// InputError); `used` receives the intrinsics with the image's size.
LoadedCloud load_depth_frame(const DepthFrameFiles& frame, const std::optional<robot_model::CameraIntrinsics>& K_given,
                             double depth_scale, robot_model::CameraIntrinsics* used);

}  // namespace doorsim::perception
