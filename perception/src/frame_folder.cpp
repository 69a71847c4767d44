#include "doorsim/perception/frame_folder.h"

#include <algorithm>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/depth_image_io.h"

namespace doorsim::perception {
namespace fs = std::filesystem;

std::vector<DepthFrameFiles> list_depth_frames(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), option, "", "no such folder");
  std::vector<DepthFrameFiles> items;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory() && fs::is_regular_file(e.path() / "depth.png")) {
      DepthFrameFiles it{e.path().filename().string(), e.path() / "depth.png", {}, {}};
      if (fs::is_regular_file(e.path() / "rgb.png")) it.rgb = e.path() / "rgb.png";
      if (fs::is_regular_file(e.path() / "camera_info.yaml")) it.camera_info = e.path() / "camera_info.yaml";
      items.push_back(it);
    } else if (e.is_regular_file() && e.path().extension() == ".png") {
      items.push_back({e.path().stem().string(), e.path(), {}, {}});
    }
  }
  std::sort(items.begin(), items.end(), [](const DepthFrameFiles& x, const DepthFrameFiles& y) { return x.name < y.name; });
  if (items.empty()) {
    throw InputError(dir.string(), option, "", "no DIR/*/depth.png frame folders and no DIR/*.png depth images");
  }
  return items;
}

LoadedCloud load_depth_frame(const DepthFrameFiles& it, const std::optional<robot_model::CameraIntrinsics>& K_given,
                             double depth_scale, robot_model::CameraIntrinsics* used) {
  robot_model::CameraIntrinsics K;
  std::string source = "--intrinsics";
  if (K_given) {
    K = *K_given;
  } else if (!it.camera_info.empty()) {
    K = parse_intrinsics(it.camera_info.string());
    source = it.camera_info.string();
  } else {
    throw InputError(it.depth.string(), "--intrinsics", "", "no --intrinsics and no camera_info.yaml beside the frame");
  }
  return load_depth_image(it.depth, K, depth_scale, it.rgb.empty() ? std::nullopt : std::optional<fs::path>(it.rgb),
                          source, used);
}

}  // namespace doorsim::perception
