// Stage 6: specular handles — holes in the door plane (thesis 5.2.5, after Rühr et al. 2012).
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {
namespace {

struct HoleInputs {
  const ImageView& view;
  const std::vector<DoorPlane>& planes;
  const DetectorParams& params;
  const cv::Mat& plane_labels;
};

// The plane most of the ring around `component` (a mask of `roi`) lies on, and how many of the
// ring's pixels are its; -1 when the ring touches no plane.
struct RingPlane {
  int plane_index = -1;
  int plane_pixels = 0;
  int ring_pixels = 0;
  cv::Mat ring;
};
RingPlane ring_plane(const cv::Mat& component, const cv::Rect& roi, const HoleInputs& in) {
  static const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {7, 7});
  RingPlane r;
  cv::Mat grown;
  cv::dilate(component, grown, kernel);
  r.ring = grown & ~component;
  r.ring_pixels = cv::countNonZero(r.ring);
  for (std::size_t k = 0; k < in.planes.size(); ++k) {
    const int n_k = cv::countNonZero(r.ring & (in.plane_labels(roi) == static_cast<int>(k + 1)));
    if (n_k > r.plane_pixels) {
      r.plane_pixels = n_k;
      r.plane_index = static_cast<int>(k);
    }
  }
  return r;
}

// The returns inside the convex hull `hull` (image pixels) that stand hole_glint_min_height_m to
// hole_glint_max_height_m in front of `plane`: a convex chrome knob's glint, where its surface
// faces the sensor.
int glint_pixels(const std::vector<cv::Point>& hull, const DoorPlane& plane, const HoleInputs& in) {
  const cv::Rect box = cv::boundingRect(hull);
  cv::Mat inside(box.size(), CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> local(hull);
  for (auto& q : local) q -= box.tl();
  cv::fillConvexPoly(inside, local, cv::Scalar(255));
  int n = 0;
  for (int v = 0; v < box.height; ++v) {
    const unsigned char* row = inside.ptr<unsigned char>(v);
    for (int u = 0; u < box.width; ++u) {
      if (!row[u] || !in.view.valid(u + box.x, v + box.y)) continue;
      const double d = plane.signed_distance(in.view.point_B(u + box.x, v + box.y));
      if (d >= in.params.hole_glint_min_height_m && d <= in.params.hole_glint_max_height_m) ++n;
    }
  }
  return n;
}

// The hole `component` (a mask of `roi`; `box` its bounding box in the image) if it is one: not
// touching the image border, ringed by one door plane, of handle size, its grasp point in the
// height band.
std::optional<HoleCluster> as_hole(const cv::Mat& component, const cv::Rect& roi, const cv::Rect& box, const HoleInputs& in) {
  const DetectorParams& params = in.params;
  const int w = in.plane_labels.cols, h = in.plane_labels.rows;
  // Reject the open background early: a region touching the image border is not enclosed.
  if (box.x == 0 || box.y == 0 || box.x + box.width == w || box.y + box.height == h) return std::nullopt;
  const RingPlane ring = ring_plane(component, roi, in);
  if (ring.plane_index < 0 || ring.ring_pixels == 0 || ring.plane_pixels < params.hole_ring_plane_fraction * ring.ring_pixels) {
    return std::nullopt;
  }
  const DoorPlane& plane = in.planes[ring.plane_index];
  // Metric size of the hole on that plane.
  const auto a = in.view.ray_plane_B(box.x, box.y, plane, 0.0);
  const auto b = in.view.ray_plane_B(box.x + box.width, box.y + box.height, plane, 0.0);
  const auto c2 = in.view.ray_plane_B(box.x + box.width, box.y, plane, 0.0);
  if (!a || !b || !c2) return std::nullopt;
  const double width_m = (*c2 - *a).norm(), height_m = (*b - *c2).norm();
  const double largest = std::max(width_m, height_m), smallest = std::min(width_m, height_m);
  if (largest < params.hole_min_extent_m || largest > params.hole_max_extent_m) return std::nullopt;
  if (smallest < 0.4 * params.hole_min_extent_m) return std::nullopt;  // gaps and shadow lines are thin

  HoleCluster hole;
  hole.box = box;
  cv::findNonZero(component, hole.pixels);
  for (auto& p : hole.pixels) p += roi.tl();
  std::vector<cv::Point> hull;
  cv::convexHull(hole.pixels, hull);
  const cv::Moments m = cv::moments(hull);
  const double cu = m.m00 > 0 ? m.m10 / m.m00 : box.x + box.width / 2.0;
  const double cv_ = m.m00 > 0 ? m.m01 / m.m00 : box.y + box.height / 2.0;
  const auto g = in.view.ray_plane_B(cu, cv_, plane, params.grasp_offset_m);
  if (!g) return std::nullopt;
  if (g->z() < params.min_height_m || g->z() > params.max_height_m) return std::nullopt;
  hole.p_BG_centroid = *g;
  hole.p_BG = *g;
  // The hole is the knob's (or lever's) silhouette joined with the reflective rose on the door
  // behind it, whose far side the camera sees past the handle: the centroid sits towards the
  // camera by about the grasp offset times the view's slant. Shift the grasp point back, along
  // the door, away from the camera.
  if (params.specular_parallax_shift > 0) {
    const Eigen::Vector3d n = plane.normal(), ray = *g - in.view.X_BC.translation();
    const double along_n = std::abs(n.dot(ray));
    if (along_n > 1e-9) {
      const Eigen::Vector3d in_plane = ray - n.dot(ray) * n;
      hole.p_BG += params.specular_parallax_shift * params.grasp_offset_m / along_n * in_plane;
    }
  }
  hole.plane_index = ring.plane_index;
  hole.extent_m = Eigen::Vector3d(width_m, height_m, 0.0);
  hole.glint_px = glint_pixels(hull, plane, in);
  return hole;
}

// Pixels per metre on the door around a region: from the mean depth of its ring's plane pixels;
// 0 when the ring touches no plane.
double door_px_per_m(const cv::Mat& component, const cv::Rect& roi, const HoleInputs& in) {
  const RingPlane ring = ring_plane(component, roi, in);
  if (ring.plane_index < 0) return 0.0;
  double depth_sum = 0;
  int depth_n = 0;
  const cv::Mat on_plane = ring.ring & (in.plane_labels(roi) == ring.plane_index + 1);
  for (int v = 0; v < on_plane.rows; ++v) {
    const unsigned char* row = on_plane.ptr<unsigned char>(v);
    for (int u = 0; u < on_plane.cols; ++u) {
      if (!row[u]) continue;
      depth_sum += in.view.cloud_C->at(u + roi.x, v + roi.y).z;
      ++depth_n;
    }
  }
  if (depth_n == 0 || depth_sum <= 0) return 0.0;
  return in.view.intrinsics.fx / (depth_sum / depth_n);
}

// A region without returns that is no hole may be a handle's hole joined to a wide one: the gap
// past an ajar door's edge, a glass or mirror panel, the open background. Everything of the
// region that a square hole_split_width_m on a side fits into is the wide part; what is left
// once it (grown by 2 px) is taken away, in pieces at least hole_split_min_width_m thick, is
// tried as holes of its own.
std::vector<HoleCluster> split_off_wide_part(const cv::Mat& component, const cv::Rect& roi, const HoleInputs& in) {
  const DetectorParams& params = in.params;
  std::vector<HoleCluster> out;
  const double px_per_m = door_px_per_m(component, roi, in);
  if (px_per_m <= 0) return out;
  const int wide_px = std::max(3, static_cast<int>(std::lround(params.hole_split_width_m * px_per_m)));
  if (cv::countNonZero(component) < wide_px * wide_px) return out;  // nothing that wide in it
  cv::Mat wide;
  cv::morphologyEx(component, wide, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {wide_px, wide_px}));
  if (cv::countNonZero(wide) == 0) return out;
  cv::dilate(wide, wide, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  const cv::Mat rest = component & ~wide;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(rest, labels, stats, centroids, 8, CV_32S);
  const double min_half_px = 0.5 * params.hole_split_min_width_m * px_per_m;
  for (int c = 1; c < n; ++c) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < params.hole_min_pixels) continue;
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT) + roi.x, stats.at<int>(c, cv::CC_STAT_TOP) + roi.y,
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    const cv::Rect piece_roi = (box + cv::Size(8, 8) - cv::Point(4, 4)) & roi;
    cv::Mat piece = (labels(piece_roi - roi.tl()) == c);
    // Thin slivers along the wide part's edge are no handle: the piece's inscribed half width.
    cv::Mat padded, distance;
    cv::copyMakeBorder(piece, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    cv::distanceTransform(padded, distance, cv::DIST_L2, 3);
    double thickest = 0;
    cv::minMaxLoc(distance, nullptr, &thickest);
    if (thickest < min_half_px) continue;
    if (auto hole = as_hole(piece, piece_roi, box, in)) out.push_back(std::move(*hole));
  }
  return out;
}

// A region without returns that is no hole may be a handle's hole joined by a thin line to
// something larger: a chrome knob on an ajar door's edge runs into the shadow line along the
// edge, which runs to the image border (dev2's `gen_0300282`: the knob lost in every view). The
// region opened with a disc hole_split_thin_m across keeps what is at least that thick; each
// piece of it is tried as a hole of its own.
std::vector<HoleCluster> split_off_thin_lines(const cv::Mat& component, const cv::Rect& roi, const HoleInputs& in) {
  const DetectorParams& params = in.params;
  std::vector<HoleCluster> out;
  const double px_per_m = door_px_per_m(component, roi, in);
  if (px_per_m <= 0) return out;
  const int thin_px = std::max(3, static_cast<int>(std::lround(params.hole_split_thin_m * px_per_m)) | 1);
  cv::Mat thick;
  cv::morphologyEx(component, thick, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {thin_px, thin_px}));
  if (cv::countNonZero(thick) == 0) return out;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(thick, labels, stats, centroids, 8, CV_32S);
  if (n <= 2 && cv::countNonZero(thick) == cv::countNonZero(component)) return out;  // nothing was cut
  for (int c = 1; c < n; ++c) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < params.hole_min_pixels) continue;
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT) + roi.x, stats.at<int>(c, cv::CC_STAT_TOP) + roi.y,
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    const cv::Rect piece_roi = (box + cv::Size(8, 8) - cv::Point(4, 4)) & roi;
    const cv::Mat piece = (labels(piece_roi - roi.tl()) == c);
    if (auto hole = as_hole(piece, piece_roi, box, in)) out.push_back(std::move(*hole));
  }
  return out;
}

}  // namespace

std::vector<HoleCluster> find_specular_handles(const ImageView& view, const std::vector<DoorPlane>& planes,
                                               const DetectorParams& params, cv::Mat& plane_labels,
                                               const NoReturns* regions) {
  std::vector<HoleCluster> out;
  const int w = static_cast<int>(view.cloud_C->width), h = static_cast<int>(view.cloud_C->height);
  // The pixels of the door plane. The plane image covers a band wider than the height filter, so
  // holes near the band's edges still have a ring.
  const double margin = 0.15;
  plane_labels = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  const double band = 1.5 * params.plane_distance_m;
  for (int v = 0; v < h; ++v) {
    unsigned char* pm = plane_labels.ptr<unsigned char>(v);
    for (int u = 0; u < w; ++u) {
      if (!view.valid(u, v)) continue;
      const Eigen::Vector3d p = view.point_B(u, v);
      if (p.z() < params.min_height_m - margin || p.z() > params.max_height_m + margin) continue;
      // The nearest plane within the band.
      double best = band;
      for (std::size_t k = 0; k < planes.size(); ++k) {
        const double d = std::abs(planes[k].signed_distance(p));
        if (d <= best) {
          best = d;
          pm[u] = static_cast<unsigned char>(k + 1);
        }
      }
    }
  }
  const HoleInputs in{view, planes, params, plane_labels};
  // Holes: connected regions without returns, ringed by the plane.
  const NoReturns own = regions ? NoReturns{} : no_returns(view, params);
  const NoReturns& r = regions ? *regions : own;
  const cv::Mat& labels = r.labels;
  const cv::Mat& stats = r.stats;
  for (int c = 1; c < r.count; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area < params.hole_min_pixels) continue;
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    const cv::Rect roi = (box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, w, h);
    const cv::Mat component = (labels(roi) == c);
    if (auto hole = as_hole(component, roi, box, in)) {
      out.push_back(std::move(*hole));
    } else {
      std::vector<HoleCluster> pieces;
      if (params.hole_split_width_m > 0) pieces = split_off_wide_part(component, roi, in);
      if (pieces.empty() && params.hole_split_thin_m > 0) pieces = split_off_thin_lines(component, roi, in);
      for (auto& piece : pieces) out.push_back(std::move(piece));
    }
  }
  return out;
}

}  // namespace doorsim::perception
