// Stage 7: which side of the door the handle is on (thesis 5.2.6): door edges as near-vertical
// lines, found by Canny + Hough on an image of each pixel's distance to the door plane. That
// image shows the door's edges (the step to the recessed or protruding wall and casing, the gap)
// whatever the colours, and also works on clouds without colour.
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

SideEstimator::SideEstimator(const ImageView& view, const DoorPlane& plane, const DetectorParams& params)
    : plane_(plane), params_(params) {
  const int w = static_cast<int>(view.cloud_C->width), h = static_cast<int>(view.cloud_C->height);
  right_B_ = plane_frame(plane, view.X_BC.translation()).linear().col(0);
  cv::Mat residual(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    unsigned char* r = residual.ptr<unsigned char>(v);
    for (int u = 0; u < w; ++u) {
      if (!view.valid(u, v)) continue;  // no return stays 0: gaps and shadows are edges too
      const double d = plane.signed_distance(view.point_B(u, v));
      r[u] = static_cast<unsigned char>(std::clamp(128.0 + d / 0.05 * 127.0, 1.0, 255.0));
    }
  }
  cv::Mat edges;
  cv::Canny(residual, edges, params.side_canny_low, params.side_canny_high);
  // Minimum segment length in pixels at the plane's distance along the optical axis.
  const auto centre = view.ray_plane_B(view.intrinsics.cx, view.intrinsics.cy, plane, 0.0);
  const double range = centre ? (*centre - view.X_BC.translation()).norm() : 1.5;
  const double min_px = std::max(10.0, params.side_min_line_m * view.intrinsics.fx / range * 0.6);
  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(edges, segments, 1, CV_PI / 180, params.side_hough_threshold, min_px, 4);
  const double cos_tilt = std::cos(params.side_max_line_tilt_rad);
  for (const auto& s : segments) {
    const auto a = view.ray_plane_B(s[0], s[1], plane, 0.0);
    const auto b = view.ray_plane_B(s[2], s[3], plane, 0.0);
    if (!a || !b) continue;
    const Eigen::Vector3d d = *b - *a;
    const double len = d.norm();
    if (len < params.side_min_line_m || std::abs(d.z()) < cos_tilt * len) continue;
    lines_.push_back(s);
    edge_offsets_m_.push_back(0.5 * (*a + *b).dot(right_B_));
    edge_heights_m_.emplace_back(std::min(a->z(), b->z()), std::max(a->z(), b->z()));
  }
}

HandleSide SideEstimator::side_of(const Eigen::Vector3d& p_BG) const {
  const double s = p_BG.dot(right_B_);
  double best = params_.side_max_edge_distance_m;
  HandleSide side = HandleSide::kUnknown;
  for (std::size_t i = 0; i < edge_offsets_m_.size(); ++i) {
    // The door edge runs past the handle's height.
    const auto [lo, hi] = edge_heights_m_[i];
    if (p_BG.z() < lo - 0.3 || p_BG.z() > hi + 0.3) continue;
    const double dist = std::abs(edge_offsets_m_[i] - s);
    if (dist < 0.02 || dist >= best) continue;  // a line through the handle is its own outline
    best = dist;
    side = edge_offsets_m_[i] > s ? HandleSide::kRight : HandleSide::kLeft;
  }
  return side;
}

}  // namespace doorsim::perception
