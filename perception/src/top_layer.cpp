// The outermost layer of a solid candidate, measured at the image's full resolution.
#include <algorithm>
#include <cmath>
#include <vector>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

Eigen::Vector2d top_layer_extent_m(const ImageView& view, const DoorPlane& plane, const Eigen::Vector3d& p_BG,
                                   const cv::Rect& box, double top_m, double layer_m, double margin_m) {
  const Eigen::Isometry3d X_FB = plane_frame(plane, p_BG).inverse();
  const cv::Rect image(0, 0, view.intrinsics.width, view.intrinsics.height);
  // The box spans the cluster's voxel centroids, up to half a voxel inside its outline: grow it.
  const double depth_m = (view.X_BC.inverse() * p_BG).z();
  const int grow = depth_m > 0 ? static_cast<int>(std::ceil(view.intrinsics.fx * margin_m / depth_m)) : 0;
  const cv::Rect b = (box + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow)) & image;
  // The top from the pixels, not the voxels: the 98th percentile of the heights in the box above
  // the door (a mixed-depth pixel at an outline can stand centimetres past the part, and a voxel
  // centroid is an average).
  struct Pixel {
    double h, x, y;
  };
  std::vector<Pixel> above;
  for (int v = b.y; v < b.y + b.height; ++v) {
    for (int u = b.x; u < b.x + b.width; ++u) {
      if (!view.valid(u, v)) continue;
      const Eigen::Vector3d p_B = view.point_B(u, v);
      const double h = plane.signed_distance(p_B);
      if (h < 0.5 * layer_m || h > top_m + layer_m) continue;
      const Eigen::Vector3d f = X_FB * p_B;
      above.push_back({h, f.x(), f.y()});
    }
  }
  if (above.size() < 4) return Eigen::Vector2d::Zero();
  std::vector<double> heights;
  heights.reserve(above.size());
  for (const Pixel& q : above) heights.push_back(q.h);
  const std::size_t k = heights.size() - 1 - heights.size() / 50;
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k), heights.end());
  const double top = std::min(heights[k], top_m);
  std::vector<double> x_F, y_F;
  for (const Pixel& q : above) {
    if (q.h < top - layer_m) continue;
    x_F.push_back(q.x);
    y_F.push_back(q.y);
  }
  if (x_F.size() < 4) return Eigen::Vector2d::Zero();
  // The 5th to 95th percentile: a mixed-depth pixel at the outline or a speck of noise that lands
  // in the layer does not widen it.
  const auto spread = [](std::vector<double>& s) {
    const std::size_t lo = s.size() / 20, hi = s.size() - 1 - s.size() / 20;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(lo), s.end());
    const double a = s[lo];
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(hi), s.end());
    return s[hi] - a;
  };
  return {spread(x_F), spread(y_F)};
}

}  // namespace doorsim::perception
