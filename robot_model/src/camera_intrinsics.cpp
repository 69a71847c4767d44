#include "doorsim/robot_model/camera_intrinsics.h"

#include <cmath>
#include <string>

#include "doorsim/core/input_error.h"

namespace doorsim::robot_model {

CameraIntrinsics CameraIntrinsics::from_hfov(int width, int height, double hfov_rad) {
  if (width < 8 || width > 4096 || height < 8 || height > 4096) {
    throw InputError("camera", "size", std::to_string(width) + "x" + std::to_string(height),
                     "image size must be 8..4096 px per side");
  }
  if (!(hfov_rad > 0.1 && hfov_rad < 3.0)) {
    throw InputError("camera", "hfov", std::to_string(hfov_rad) + " rad",
                     "horizontal field of view must be within (0.1, 3.0) rad");
  }
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.fy = k.fx;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

CameraIntrinsics CameraIntrinsics::xtion() { return from_hfov(640, 480, 58.0 * M_PI / 180.0); }

double CameraIntrinsics::hfov_rad() const { return 2.0 * std::atan(0.5 * width / fx); }
double CameraIntrinsics::vfov_rad() const { return 2.0 * std::atan(0.5 * height / fy); }

Eigen::Vector3d CameraIntrinsics::ray(double u, double v) const {
  return Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
}

Eigen::Vector3d CameraIntrinsics::back_project(double u, double v, double depth_m) const {
  return ray(u, v) * depth_m;
}

std::optional<Eigen::Vector2d> CameraIntrinsics::project(const Eigen::Vector3d& p_C) const {
  if (!(p_C.z() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy);
}

bool CameraIntrinsics::contains(double u, double v) const {
  return u >= -0.5 && u < width - 0.5 && v >= -0.5 && v < height - 0.5;
}

}  // namespace doorsim::robot_model
