// Stage 6: specular handles — holes in the door plane (thesis 5.2.5, after Rühr et al. 2012).
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

std::vector<HoleCluster> find_specular_handles(const ImageView& view, const std::vector<DoorPlane>& planes,
                                               const DetectorParams& params, cv::Mat& plane_labels) {
  std::vector<HoleCluster> out;
  const int w = static_cast<int>(view.cloud_C->width), h = static_cast<int>(view.cloud_C->height);
  // Binary images: pixels without returns, and pixels of the door plane. The plane image covers
  // a band wider than the height filter, so holes near the band's edges still have a ring.
  const double margin = 0.15;
  plane_labels = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  cv::Mat invalid(h, w, CV_8UC1, cv::Scalar(0));
  const double band = 1.5 * params.plane_distance_m;
  for (int v = 0; v < h; ++v) {
    unsigned char* pm = plane_labels.ptr<unsigned char>(v);
    unsigned char* iv = invalid.ptr<unsigned char>(v);
    for (int u = 0; u < w; ++u) {
      if (!view.valid(u, v)) {
        iv[u] = 255;
        continue;
      }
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
  // Holes: connected regions without returns (the XOR of the two images, inside the plane).
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(invalid, labels, stats, centroids, 8, CV_32S);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {7, 7});
  for (int c = 1; c < n; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area < params.hole_min_pixels) continue;
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    // Reject the open background early: a region touching the image border is not enclosed.
    if (box.x == 0 || box.y == 0 || box.x + box.width == w || box.y + box.height == h) continue;
    // Enclosed by a door plane: most of a ring around the hole is pixels of one plane.
    const cv::Rect roi = (box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, w, h);
    const cv::Mat component = (labels(roi) == c);
    cv::Mat grown;
    cv::dilate(component, grown, kernel);
    const cv::Mat ring = grown & ~component;
    const int ring_pixels = cv::countNonZero(ring);
    int plane_index = -1, ring_plane = 0;
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const int n_k = cv::countNonZero(ring & (plane_labels(roi) == static_cast<int>(k + 1)));
      if (n_k > ring_plane) {
        ring_plane = n_k;
        plane_index = static_cast<int>(k);
      }
    }
    if (plane_index < 0 || ring_pixels == 0 || ring_plane < params.hole_ring_plane_fraction * ring_pixels) continue;
    const DoorPlane& plane = planes[plane_index];
    // Metric size of the hole on that plane.
    const auto a = view.ray_plane_B(box.x, box.y, plane, 0.0);
    const auto b = view.ray_plane_B(box.x + box.width, box.y + box.height, plane, 0.0);
    const auto c2 = view.ray_plane_B(box.x + box.width, box.y, plane, 0.0);
    if (!a || !b || !c2) continue;
    const double width_m = (*c2 - *a).norm(), height_m = (*b - *c2).norm();
    const double largest = std::max(width_m, height_m), smallest = std::min(width_m, height_m);
    if (largest < params.hole_min_extent_m || largest > params.hole_max_extent_m) continue;
    if (smallest < 0.4 * params.hole_min_extent_m) continue;  // gaps and shadow lines are thin

    HoleCluster hole;
    hole.box = box;
    cv::findNonZero(component, hole.pixels);
    for (auto& p : hole.pixels) p += roi.tl();
    std::vector<cv::Point> hull;
    cv::convexHull(hole.pixels, hull);
    const cv::Moments m = cv::moments(hull);
    const double cu = m.m00 > 0 ? m.m10 / m.m00 : box.x + box.width / 2.0;
    const double cv_ = m.m00 > 0 ? m.m01 / m.m00 : box.y + box.height / 2.0;
    const auto g = view.ray_plane_B(cu, cv_, plane, params.grasp_offset_m);
    if (!g) continue;
    if (g->z() < params.min_height_m || g->z() > params.max_height_m) continue;
    hole.p_BG_centroid = *g;
    hole.p_BG = *g;
    // The hole is the knob's (or lever's) silhouette joined with the reflective rose on the door
    // behind it, whose far side the camera sees past the handle: the centroid sits towards the
    // camera by about the grasp offset times the view's slant. Shift the grasp point back, along
    // the door, away from the camera.
    if (params.specular_parallax_shift > 0) {
      const Eigen::Vector3d n = plane.normal(), ray = *g - view.X_BC.translation();
      const double along_n = std::abs(n.dot(ray));
      if (along_n > 1e-9) {
        const Eigen::Vector3d in_plane = ray - n.dot(ray) * n;
        hole.p_BG += params.specular_parallax_shift * params.grasp_offset_m / along_n * in_plane;
      }
    }
    hole.plane_index = plane_index;
    hole.extent_m = Eigen::Vector3d(width_m, height_m, 0.0);
    out.push_back(std::move(hole));
  }
  return out;
}

}  // namespace doorsim::perception
