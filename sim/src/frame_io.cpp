#include "doorsim/sim/frame_io.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/image_write.h"

namespace doorsim::sim {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"translation", vec(X.translation())}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}


}  // namespace

cv::Mat depth_to_mm16(const cv::Mat& depth_m) {
  cv::Mat mm(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* z = depth_m.ptr<float>(r);
    std::uint16_t* d = mm.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = std::isfinite(z[c]) ? std::round(z[c] * 1000.0) : 0.0;
      d[c] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
    }
  }
  return mm;
}

nlohmann::json truth_json(const Frame& f) {
  nlohmann::json j;
  j["format"] = "doorsim.truth/1";
  const scenes::SceneTruth& t = *f.truth;
  j["scene"] = t.scene;
  j["sensor"] = {{"profile", f.sensor}, {"seed", f.sensor_seed}};
  j["family"] = t.family;
  const auto& k = f.intrinsics;
  j["camera"] = {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}};
  j["X_WC"] = pose(f.X_WC);
  j["X_WB"] = pose(f.X_WB);
  j["X_BC"] = pose(f.X_BC);
  nlohmann::json joints;
  for (int i = 0; i < 4; ++i) joints[robot_model::joint_names()[i]] = robot_model::joint_value(f.joints, i);
  j["joints_rad"] = joints;
  nlohmann::json door = {{"present", t.door.present}};
  if (t.door.present) {
    door["hinge_side"] = scenes::to_string(t.door.hinge_side);
    door["width_m"] = t.door.width_m;
    door["height_m"] = t.door.height_m;
    door["ajar_deg"] = t.door.ajar_rad * 180.0 / M_PI;
    door["normal_W"] = vec(t.door.normal_W);
    door["X_WD"] = pose(t.door.X_WD);
  }
  j["door"] = door;
  const Eigen::Isometry3d X_CW = f.X_WC.inverse();
  nlohmann::json handles = nlohmann::json::array();
  for (const auto& h : t.handles) {
    const Eigen::Vector3d p_CG = X_CW * h.p_WG;
    nlohmann::json jh = {{"name", h.name},
                         {"kind", h.kind},
                         {"type", h.type},
                         {"side", scenes::to_string(h.side)},
                         {"material", scenes::to_string(h.material)},
                         {"p_WG", vec(h.p_WG)},
                         {"p_CG", vec(p_CG)},
                         {"axis_W", vec(h.axis_W)}, {"grip_half_length_m", h.grip_half_length_m}};
    const auto uv = k.project(p_CG);
    if (uv && k.contains(uv->x(), uv->y())) {
      jh["pixel"] = {uv->x(), uv->y()};
    } else {
      jh["pixel"] = nullptr;
    }
    handles.push_back(jh);
  }
  j["handles"] = handles;
  nlohmann::json legend;
  for (auto c : scenes::all_semantic_classes()) legend[std::to_string(static_cast<int>(c))] = scenes::to_string(c);
  j["label_values"] = legend;
  return j;
}

void write_frame(const std::filesystem::path& dir, const Frame& f) {
  write_atomically(dir / "cloud.pcd", [&](const std::filesystem::path& tmp) {
    if (pcl::io::savePCDFileBinary(tmp.string(), *f.cloud_C) != 0) throw std::runtime_error("PCD write failed");
  });
  write_image_atomically(dir / "depth.png", depth_to_mm16(f.depth_m));
  write_image_atomically(dir / "labels.png", f.labels);
  write_image_atomically(dir / "dropout.png", f.dropout);
  if (!f.bgr.empty()) write_image_atomically(dir / "rgb.png", f.bgr);
  write_text_atomically(dir / "truth.json", truth_json(f).dump(2) + "\n");
}

}  // namespace doorsim::sim
