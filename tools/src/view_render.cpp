#include "view_render.h"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/scenes/scene_builder.h"

namespace doorsim::tools {

sim::Frame render_view(const scenes::SceneSpec& spec, const sim::ViewRequest& view,
                       const sim::SensorProfile& sensor) {
  auto scene = sim::SceneModel::compile(scenes::build_scene(spec), robot_model::CameraIntrinsics::xtion());
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  sim::FrameSource source(scene, robot, sensor);
  return source.render(view);
}

void print_frame_summary(std::ostream& out, const sim::Frame& f) {
  const Eigen::Vector3d p = f.X_WC.translation();
  int returns = 0;
  for (int r = 0; r < f.depth_m.rows; ++r)
    for (int c = 0; c < f.depth_m.cols; ++c) returns += std::isfinite(f.depth_m.at<float>(r, c)) ? 1 : 0;
  out << fmt::format("  camera at ({:.3f}, {:.3f}, {:.3f}) m in W; head pan {:.1f} deg, tilt {:.1f} deg; "
                     "{:.1f}% of pixels have depth ({} sensor, seed {})\n",
                     p.x(), p.y(), p.z(), f.joints.head_1 * 180 / M_PI, f.joints.head_2 * 180 / M_PI,
                     100.0 * returns / (f.depth_m.rows * f.depth_m.cols), f.sensor, f.sensor_seed);
  if (f.truth->handles.empty()) out << "  no handle in this scene\n";
  for (const auto& h : f.truth->handles) {
    const Eigen::Vector3d p_CG = f.X_WC.inverse() * h.p_WG;
    const auto uv = f.intrinsics.project(p_CG);
    const bool in_image = uv && f.intrinsics.contains(uv->x(), uv->y());
    out << fmt::format("  handle {} ({} Type {}, {}, {} side): p_CG = ({:.3f}, {:.3f}, {:.3f}) m, {}\n", h.name,
                       h.kind, h.type, scenes::to_string(h.material), scenes::to_string(h.side), p_CG.x(),
                       p_CG.y(), p_CG.z(),
                       in_image ? fmt::format("pixel ({:.0f}, {:.0f})", uv->x(), uv->y()) : "outside the image");
  }
}

cv::Mat frame_overview(const sim::Frame& f) {
  const cv::Size half(f.depth_m.cols / 2, f.depth_m.rows / 2);
  cv::Mat colour = f.bgr.empty() ? cv::Mat(f.depth_m.size(), CV_8UC3, cv::Scalar(0, 0, 0)) : f.bgr;
  cv::Mat depth8(f.depth_m.size(), CV_8UC1), valid(f.depth_m.size(), CV_8UC1);
  for (int r = 0; r < f.depth_m.rows; ++r) {
    for (int c = 0; c < f.depth_m.cols; ++c) {
      const float z = f.depth_m.at<float>(r, c);
      valid.at<unsigned char>(r, c) = std::isfinite(z) ? 255 : 0;
      depth8.at<unsigned char>(r, c) =
          std::isfinite(z) ? static_cast<unsigned char>(std::clamp((z - 0.5) / 3.0, 0.0, 1.0) * 255) : 0;
    }
  }
  cv::Mat depth_bgr, labels_bgr;
  cv::applyColorMap(depth8, depth_bgr, cv::COLORMAP_TURBO);
  depth_bgr.setTo(cv::Scalar(0, 0, 0), ~valid);
  cv::Mat labels_scaled;
  f.labels.convertTo(labels_scaled, CV_8UC1, 8.0);
  cv::applyColorMap(labels_scaled, labels_bgr, cv::COLORMAP_JET);
  labels_bgr.setTo(cv::Scalar(0, 0, 0), f.labels == 0);
  cv::Mat a, b, c, row;
  cv::resize(colour, a, half, 0, 0, cv::INTER_AREA);
  cv::resize(depth_bgr, b, half, 0, 0, cv::INTER_NEAREST);
  cv::resize(labels_bgr, c, half, 0, 0, cv::INTER_NEAREST);
  cv::hconcat(std::vector<cv::Mat>{a, b, c}, row);
  cv::putText(row, f.truth->scene, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
  return row;
}

}  // namespace doorsim::tools
