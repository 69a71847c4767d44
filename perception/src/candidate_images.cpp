// Stage 8: the candidate's images (thesis 5.2.7). The shadow image ("final solution"): points on
// top of the door plane are removed, the remaining door-plane points are seen by a virtual camera
// in front of the candidate along the plane normal — an orthographic view at a fixed metric scale,
// so the image does not depend on where the robot stood — and binarized: data black, none white.
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {
namespace {

void splat(cv::Mat& img, double x_px, double y_px, int half, unsigned char value, bool keep_max) {
  const int cx = static_cast<int>(std::floor(x_px)), cy = static_cast<int>(std::floor(y_px));
  for (int y = cy - half; y <= cy + half; ++y) {
    if (y < 0 || y >= img.rows) continue;
    unsigned char* row = img.ptr<unsigned char>(y);
    for (int x = cx - half; x <= cx + half; ++x) {
      if (x < 0 || x >= img.cols) continue;
      row[x] = keep_max ? std::max(row[x], value) : value;
    }
  }
}

}  // namespace

CandidateImages candidate_images(const ImageView* view, const CloudB* unorganized_B, const DoorPlane& plane,
                                 const Eigen::Vector3d& p_BG, double top_m, const DetectorParams& params,
                                 const cv::Mat* patches) {
  const int size = params.image_size_px;
  const double scale = params.image_scale_m_per_px;
  const double half_m = 0.5 * size * scale;
  const Eigen::Isometry3d X_BF = plane_frame(plane, p_BG);
  const Eigen::Isometry3d X_FB = X_BF.inverse();
  CandidateImages img;
  img.shadow = cv::Mat(size, size, CV_8UC1, cv::Scalar(255));
  const bool height = params.extra_images || params.height_image;
  if (height) img.height = cv::Mat(size, size, CV_8UC1, cv::Scalar(0));
  if (params.extra_images) img.hole = cv::Mat(size, size, CV_8UC1, cv::Scalar(0));
  const double top = std::max(top_m, 0.02);
  auto paint = [&](const Eigen::Vector3d& p_B, double spacing_m) {
    const Eigen::Vector3d f = X_FB * p_B;
    if (std::abs(f.x()) > half_m + 0.01 || std::abs(f.y()) > half_m + 0.01) return;
    const double x = f.x() / scale + 0.5 * size, y = f.y() / scale + 0.5 * size;
    // Splat each point over the gap to its neighbours, so a dense surface paints solid black.
    const int half = std::clamp(static_cast<int>(spacing_m / scale + 0.5), 0, 3);
    const double sd = -f.z();  // height above the plane, towards the robot
    if (std::abs(sd) <= params.image_plane_band_m) splat(img.shadow, x, y, half, 0, false);
    if (height && sd > -params.image_plane_band_m) {
      const double value = std::clamp(sd / top, 0.0, 1.0) * 254.0 + 1.0;
      splat(img.height, x, y, half, static_cast<unsigned char>(value), true);
    }
  };
  if (view != nullptr) {
    // Only the pixels that can land in the window: project its corners into the image.
    int u0 = view->intrinsics.width, v0 = view->intrinsics.height, u1 = -1, v1 = -1;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Eigen::Vector3d corner = X_BF * Eigen::Vector3d(sx * half_m, sy * half_m, 0.0);
        const auto px = view->pixel_of(corner);
        if (!px) continue;
        u0 = std::min(u0, static_cast<int>(px->x()) - 4);
        u1 = std::max(u1, static_cast<int>(px->x()) + 4);
        v0 = std::min(v0, static_cast<int>(px->y()) - 4);
        v1 = std::max(v1, static_cast<int>(px->y()) + 4);
      }
    }
    u0 = std::max(u0, 0);
    v0 = std::max(v0, 0);
    u1 = std::min(u1, view->intrinsics.width - 1);
    v1 = std::min(v1, view->intrinsics.height - 1);
    const Eigen::Vector3d o = view->X_BC.translation();
    const Eigen::Vector3d n = plane.normal();
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        if (view->valid(u, v)) {
          const Eigen::Vector3d p = view->point_B(u, v);
          // Spacing of neighbouring samples on the plane: range / f, stretched by obliquity.
          const Eigen::Vector3d ray = p - o;
          const double range = ray.norm();
          const double cosine = std::max(0.3, std::abs(n.dot(ray)) / range);
          paint(p, range / view->intrinsics.fx / cosine);
        } else {
          const bool patch = patches != nullptr && !patches->empty() && patches->at<unsigned char>(v, u) != 0;
          if (!params.extra_images && !patch) continue;
          const auto q = view->ray_plane_B(u, v, plane, 0.0);
          if (!q) continue;
          const Eigen::Vector3d f = X_FB * *q;
          if (std::abs(f.x()) > half_m || std::abs(f.y()) > half_m) continue;
          const double range = (*q - o).norm();
          const double cosine = std::max(0.3, std::abs(n.dot(*q - o)) / range);
          const int half = std::clamp(static_cast<int>(range / view->intrinsics.fx / cosine / scale + 0.5), 0, 3);
          const double x = f.x() / scale + 0.5 * size, y = f.y() / scale + 0.5 * size;
          if (params.extra_images) splat(img.hole, x, y, half, 255, false);
          if (patch) splat(img.shadow, x, y, half, 0, false);  // door the sensor cannot see
        }
      }
    }
  } else if (unorganized_B != nullptr) {
    for (const auto& p : *unorganized_B) paint(p.getVector3fMap().cast<double>(), scale);
  }
  return img;
}

}  // namespace doorsim::perception
