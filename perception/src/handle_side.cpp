// Stage 7: which side of the door the handle is on (thesis 5.2.6). The door edge nearest the
// handle tells: walking along the plane, the first other surface (the wall a door is recessed
// from, its casing) at the handle's height; failing that, near-vertical lines found by Canny + Hough
// on an image of each pixel's distance to the door plane (which shows the door's edges whatever the
// colours, and works on clouds without colour).
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

namespace {
constexpr double kSelfClearance_m = 0.03;  ///< past a candidate's half width, where its door edge may begin
/// A door edge's other surface (a jamb, a casing, the wall a leaf is recessed from) runs the height
/// of the door: in a 1 cm column, at least kEdgeMinCells of the 1 cm cells within ±kEdgeHalfSpan
/// of the candidate's height hold voxels off the plane. The fringe of the candidate's own posts
/// (mixed depths at a post's outline, seen obliquely, land a few cm past its end) or a small
/// fixture beside it spans a few cells; session 16 found a 39 cm towel bar centred on a leaf
/// accepted with "an edge" 24 cm away that was its post's fringe (dev gen_0300001).
constexpr int kEdgeHalfSpan = 10;
constexpr int kEdgeMinCells = 10;
/// Smaller patches of no return in the residual image are speckle, not a door's gap or shadow.
constexpr int kMinGapPixels = 40;
}  // namespace

SideEstimator::SideEstimator(const ImageView* view_ptr, const CloudB& voxels, const std::vector<int>& plane_inliers,
                             const DoorPlane& plane, const DetectorParams& params)
    : plane_(plane), params_(params) {
  right_B_ = plane_frame(plane, Eigen::Vector3d::Zero()).linear().col(0);
  // Voxels off this plane, on a 1 cm grid (horizontal position along `right`, height).
  std::vector<char> is_inlier(voxels.size(), 0);
  for (int i : plane_inliers) is_inlier[i] = 1;
  std::vector<std::pair<int, int>> cells;
  int hmin = 1 << 30, hmax = -(1 << 30), vmin = 1 << 30, vmax = -(1 << 30);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    if (is_inlier[i]) continue;
    const Eigen::Vector3d p = voxels[i].getVector3fMap().cast<double>();
    // A real step (a recess, a casing), well above the sensor's noise on a voxel.
    if (std::abs(plane.signed_distance(p)) <= params.side_min_step_m) continue;
    const int hc = static_cast<int>(std::floor(p.dot(right_B_) / 0.01));
    const int vc = static_cast<int>(std::floor(p.z() / 0.01));
    cells.emplace_back(hc, vc);
    hmin = std::min(hmin, hc);
    hmax = std::max(hmax, hc);
    vmin = std::min(vmin, vc);
    vmax = std::max(vmax, vc);
  }
  if (!cells.empty()) {
    h0_ = hmin;
    v0_ = vmin;
    nh_ = hmax - hmin + 1;
    nv_ = vmax - vmin + 1;
    grid_.assign(static_cast<std::size_t>(nh_) * nv_, 0);
    for (const auto& [hc, vc] : cells) grid_[static_cast<std::size_t>(vc - v0_) * nh_ + (hc - h0_)]++;
  }
  if (view_ptr != nullptr) view_ = *view_ptr;
}

void SideEstimator::find_lines() const {
  lines_done_ = true;
  if (!view_) return;
  const ImageView& view = *view_;
  const DoorPlane& plane = plane_;
  const DetectorParams& params = params_;
  const int w = static_cast<int>(view.cloud_C->width), h = static_cast<int>(view.cloud_C->height);
  cv::Mat residual(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    unsigned char* r = residual.ptr<unsigned char>(v);
    for (int u = 0; u < w; ++u) {
      if (!view.valid(u, v)) continue;  // no return stays 0: gaps and shadows are edges too
      const double d = plane.signed_distance(view.point_B(u, v));
      r[u] = static_cast<unsigned char>(std::clamp(128.0 + d / 0.05 * 127.0, 1.0, 255.0));
    }
  }
  // Isolated dropouts (a dark or glossy leaf's speckle) are not edges: Canny outlines each, and the
  // Hough transform, bridging 4 px gaps, chains them into "lines" (session 16: a towel bar in the
  // middle of a dark leaf was given an edge 20 cm away that way, dev gen_0300199). Patches of no
  // return smaller than kMinGapPixels (4-connected) are taken as on the plane; the gap around a
  // leaf and a jamb's shadow, however thin, run the door's height and stay.
  {
    cv::Mat none = residual == 0, labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(none, labels, stats, centroids, 4, CV_32S);
    std::vector<char> small(static_cast<std::size_t>(n), 0);
    for (int i = 1; i < n; ++i) small[static_cast<std::size_t>(i)] = stats.at<int>(i, cv::CC_STAT_AREA) < kMinGapPixels;
    for (int v = 0; v < h; ++v) {
      const int* l = labels.ptr<int>(v);
      unsigned char* r = residual.ptr<unsigned char>(v);
      for (int u = 0; u < w; ++u)
        if (l[u] > 0 && small[static_cast<std::size_t>(l[u])]) r[u] = 128;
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
    edge_offsets_m_.push_back(0.5 * (*a + *b).dot(right_B_));
    edge_heights_m_.emplace_back(std::min(a->z(), b->z()), std::max(a->z(), b->z()));
  }
}

bool SideEstimator::other_structure(int hc, int vc) const {
  const int i = hc - h0_, j = vc - v0_;
  return i >= 0 && j >= 0 && i < nh_ && j < nv_ && grid_[static_cast<std::size_t>(j) * nh_ + i];
}

SideEstimate SideEstimator::side_of(const Eigen::Vector3d& p_BG, double half_width_m) const {
  const double s = p_BG.dot(right_B_);
  // 1. The nearest other surface along the plane, at the candidate's height (±10 cm), beyond the
  //    candidate itself: ten or more such cells in a 1 cm column make an edge. The scan starts
  //    kSelfClearance_m past the candidate's half width: its own ends (a bar's posts, a voxel's
  //    worth of noise) are not an edge, and a jamb, casing or wall beyond the door is wider than that.
  if (!grid_.empty()) {
    const int hs = static_cast<int>(std::floor(s / 0.01));
    const int vs = static_cast<int>(std::floor(p_BG.z() / 0.01));
    const int start = static_cast<int>(std::ceil((half_width_m + kSelfClearance_m) / 0.01));
    const int limit = static_cast<int>(params_.side_max_edge_distance_m / 0.01);
    int best = limit + 1;
    HandleSide side = HandleSide::kUnknown;
    for (int dir : {+1, -1}) {
      for (int step = start; step < best; ++step) {
        int hits = 0;
        for (int dv = -kEdgeHalfSpan; dv <= kEdgeHalfSpan; ++dv) hits += other_structure(hs + dir * step, vs + dv) ? 1 : 0;
        if (hits >= kEdgeMinCells) {
          best = step;
          side = dir > 0 ? HandleSide::kRight : HandleSide::kLeft;
          break;
        }
      }
    }
    if (side != HandleSide::kUnknown) return {side, best * 0.01};
  }
  // 2. The nearest near-vertical image line.
  if (!lines_done_) find_lines();
  SideEstimate found;
  double best = params_.side_max_edge_distance_m;
  for (std::size_t i = 0; i < edge_offsets_m_.size(); ++i) {
    // The door edge runs past the handle's height.
    const auto [lo, hi] = edge_heights_m_[i];
    if (p_BG.z() < lo - 0.3 || p_BG.z() > hi + 0.3) continue;
    const double dist = std::abs(edge_offsets_m_[i] - s);
    // A line through the candidate is its own outline (a bar's posts, a plate's sides): as in 1.,
    // only lines beyond its half width count.
    if (dist < std::max(0.02, half_width_m + kSelfClearance_m) || dist >= best) continue;
    best = dist;
    found = {edge_offsets_m_[i] > s ? HandleSide::kRight : HandleSide::kLeft, dist};
  }
  return found;
}

}  // namespace doorsim::perception
