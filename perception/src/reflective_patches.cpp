// Reflective patches: regions without returns that are wide and lie on a door plane — a chrome
// push plate, a glass panel, a mirror. The sensor sees no door there, but it is door, not a
// handle's shadow: a handle's shadow is no wider than the handle. The shadow image paints them
// as door (candidate_images), so a knob beside a push plate looks like a knob on a door. Only
// regions enclosed in the image and ringed by plane pixels (hole_ring_plane_fraction) count.
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

cv::Mat reflective_patches(const ImageView& view, const cv::Mat& plane_labels, const DetectorParams& params,
                           const NoReturns* regions) {
  const int w = view.intrinsics.width, h = view.intrinsics.height;
  cv::Mat patches(h, w, CV_8UC1, cv::Scalar(0));
  if (params.shadow_fill_width_m <= 0 || plane_labels.empty()) return patches;
  static const cv::Mat ring_kernel = cv::getStructuringElement(cv::MORPH_RECT, {7, 7});
  const NoReturns own = regions ? NoReturns{} : no_returns(view, params);
  const NoReturns& r = regions ? *regions : own;
  const cv::Mat& labels = r.labels;
  const cv::Mat& stats = r.stats;
  for (int c = 1; c < r.count; ++c) {
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    if (std::min(box.width, box.height) < 3) continue;
    // Enclosed: a region reaching the image border may be the open background past a door edge.
    if (box.x == 0 || box.y == 0 || box.br().x == w || box.br().y == h) continue;
    const cv::Rect roi = (box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, w, h);
    const cv::Mat component = (labels(roi) == c);
    // Pixels per metre on the door around it: the mean depth of its ring's door-plane pixels.
    cv::Mat ring;
    cv::dilate(component, ring, ring_kernel);
    ring &= ~component;
    const cv::Mat on_plane = ring & (plane_labels(roi) > 0);
    const int ring_n = cv::countNonZero(ring), plane_n = cv::countNonZero(on_plane);
    if (plane_n == 0 || plane_n < params.hole_ring_plane_fraction * ring_n) continue;
    double depth_sum = 0;
    for (int v = 0; v < on_plane.rows; ++v) {
      const unsigned char* row = on_plane.ptr<unsigned char>(v);
      for (int u = 0; u < on_plane.cols; ++u) {
        if (row[u]) depth_sum += view.cloud_C->at(u + roi.x, v + roi.y).z;
      }
    }
    if (depth_sum <= 0) continue;
    const double px_per_m = view.intrinsics.fx / (depth_sum / plane_n);
    const int wide_px = std::max(3, static_cast<int>(std::lround(params.shadow_fill_width_m * px_per_m)));
    if (box.width < wide_px || box.height < wide_px) continue;
    // What of it a square that wide fits into: the patch, without the narrower parts joined to it
    // (a handle's own hole or shadow beside the plate stays a hole).
    cv::Mat wide;
    cv::morphologyEx(component, wide, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {wide_px, wide_px}));
    patches(roi) |= wide;
  }
  return patches;
}

}  // namespace doorsim::perception
