#include "doorsim/sim/sensor_compare.h"

#include <cmath>

#include "doorsim/core/input_error.h"
#include "doorsim/scenes/scene_builder.h"
#include "doorsim/sim/renderer.h"
#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {

robot_model::CameraIntrinsics intrinsics_from_points(const cv::Mat& xyz, const std::string& source) {
  robot_model::CameraIntrinsics k;
  k.width = xyz.cols;
  k.height = xyz.rows;
  k.cx = (k.width - 1) / 2.0;
  k.cy = (k.height - 1) / 2.0;
  // u − cx = f·x/z, v − cy = f·y/z: one focal length by least squares over both.
  double sxx = 0.0, sxy = 0.0;
  int n = 0;
  for (int v = 0; v < xyz.rows; ++v)
    for (int u = 0; u < xyz.cols; ++u) {
      const cv::Vec3f p = xyz.at<cv::Vec3f>(v, u);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[2] <= 0.0f) continue;
      const double a = p[0] / p[2], b = p[1] / p[2];
      sxx += a * a + b * b;
      sxy += a * (u - k.cx) + b * (v - k.cy);
      ++n;
    }
  if (n < 1000 || sxx <= 0.0) {
    throw InputError(source, "", "", "too few points with depth to estimate the focal length (" + std::to_string(n) + ")");
  }
  k.fx = k.fy = sxy / sxx;
  return k;
}

SensorComparison compare_plane_with_real(const cv::Mat& real_depth_m, const robot_model::CameraIntrinsics& k,
                                         const PixelBox& box, const SensorProfile& profile, std::uint64_t seed) {
  SensorComparison out;
  out.real = measure_plane_patch(real_depth_m, k, box);

  // One large wall, well above the scene's floor and in front of its wall: its face is the plane
  // x = x_face of W, facing +x.
  scenes::SceneBuild build = scenes::build_scene(
      scenes::parse_scene_spec("family: calibration\nwall: {width: 10, height: 5}\n", "sensor-compare plane"));
  const double x_face = 5.0, z_centre = 30.0;
  scenes::GeomSpec plane;
  plane.name = "compare_plane";
  plane.shape = scenes::GeomShape::kBox;
  plane.size = {0.05, 20.0, 19.0};
  plane.X_WG.translation() = Eigen::Vector3d(x_face - 0.05, 0.0, z_centre);
  plane.rgba = {0.7, 0.7, 0.7, 1};
  plane.cls = scenes::SemanticClass::kWall;
  build.geoms.push_back(plane);
  build.truth.geoms.push_back({plane.name, plane.cls, plane.material, -1});

  // Camera: the fitted plane's normal towards the camera, m_C = −n_C, must be +x of W; W's z is
  // the camera's up (−y of C) made orthogonal to it (or x of C when the plane faces up/down the image).
  const Eigen::Vector3d m_C = -out.real.n_C;
  Eigen::Vector3d up_C = Eigen::Vector3d(0, -1, 0) - Eigen::Vector3d(0, -1, 0).dot(m_C) * m_C;
  if (up_C.norm() < 1e-3) up_C = Eigen::Vector3d(1, 0, 0) - m_C.x() * m_C;
  up_C.normalize();
  Eigen::Matrix3d R_WC;
  R_WC.row(0) = m_C.transpose();
  R_WC.row(2) = up_C.transpose();
  R_WC.row(1) = up_C.cross(m_C).transpose();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(x_face + out.real.distance_m, 0.0, z_centre);

  const auto scene = SceneModel::compile(build, k);
  Renderer renderer(scene);
  const RenderImages ideal = renderer.render(X_WC, false);
  SensorModel model(profile);
  const SensorOutput sensed = model.is_ideal() ? SensorOutput{ideal.depth_m, cv::Mat()} : model.apply(ideal, X_WC, renderer, seed);
  out.sim = measure_plane_patch(sensed.depth_m, k, box);
  return out;
}

}  // namespace doorsim::sim
