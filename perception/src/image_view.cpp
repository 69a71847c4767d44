// Image geometry of an organized cloud: pixels ↔ points ↔ rays, and intrinsics from the cloud.
#include <cmath>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

bool ImageView::valid(int u, int v) const {
  const auto& p = cloud_C->at(u, v);
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

Eigen::Vector3d ImageView::point_B(int u, int v) const {
  const auto& p = cloud_C->at(u, v);
  return X_BC * Eigen::Vector3d(p.x, p.y, p.z);
}

std::optional<Eigen::Vector3d> ImageView::ray_plane_B(double u, double v, const DoorPlane& plane, double offset_m) const {
  const Eigen::Vector3d o = X_BC.translation();
  const Eigen::Vector3d dir = X_BC.linear() * intrinsics.ray(u, v);
  const Eigen::Vector3d n = plane.normal();
  const double denom = n.dot(dir);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = (offset_m - plane.coefficients_B[3] - n.dot(o)) / denom;
  if (!(t > 0)) return std::nullopt;
  return o + t * dir;
}

std::optional<Eigen::Vector2d> ImageView::pixel_of(const Eigen::Vector3d& p_B) const {
  return intrinsics.project(X_BC.inverse() * p_B);
}

std::optional<robot_model::CameraIntrinsics> estimate_intrinsics(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud) {
  if (cloud.height <= 1 || cloud.width <= 1) return std::nullopt;
  // Two independent 1-D least-squares fits: u against x/z, v against y/z.
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  int n = 0;
  for (std::uint32_t v = 0; v < cloud.height; v += 3) {
    for (std::uint32_t u = 0; u < cloud.width; u += 3) {
      const auto& p = cloud.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.z <= 0) continue;
      const double a = p.x / p.z, b = p.y / p.z;
      su += u; sa += a; saa += a * a; sau += a * u;
      sv += v; sb += b; sbb += b * b; sbv += b * v;
      ++n;
    }
  }
  if (n < 200) return std::nullopt;
  const double da = n * saa - sa * sa, db = n * sbb - sb * sb;
  if (std::abs(da) < 1e-12 || std::abs(db) < 1e-12) return std::nullopt;
  robot_model::CameraIntrinsics k;
  k.width = static_cast<int>(cloud.width);
  k.height = static_cast<int>(cloud.height);
  k.fx = (n * sau - sa * su) / da;
  k.cx = (su - k.fx * sa) / n;
  k.fy = (n * sbv - sb * sv) / db;
  k.cy = (sv - k.fy * sb) / n;
  if (!(k.fx > 10 && k.fy > 10)) return std::nullopt;
  // The fit must explain the pixels: a cloud that is "organized" but not a pinhole image is not.
  double err2 = 0;
  int m = 0;
  for (std::uint32_t v = 0; v < cloud.height; v += 7) {
    for (std::uint32_t u = 0; u < cloud.width; u += 7) {
      const auto& p = cloud.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.z) || p.z <= 0) continue;
      const double eu = k.fx * p.x / p.z + k.cx - u, ev = k.fy * p.y / p.z + k.cy - v;
      err2 += eu * eu + ev * ev;
      ++m;
    }
  }
  if (m == 0 || std::sqrt(err2 / m) > 1.0) return std::nullopt;
  return k;
}

}  // namespace doorsim::perception
