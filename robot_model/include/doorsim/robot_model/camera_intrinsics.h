#pragma once
// Pinhole intrinsics of the head depth camera, in pixels.
//
// Pixel convention: integer (u, v) is the centre of the pixel in column u, row v; u grows to the
// right (+x of C), v grows downwards (+y of C). With a centred principal point,
// cx = (width - 1) / 2 and cy = (height - 1) / 2. Pixels are square (fx = fy): that is what the
// renderer can reproduce.
#include <Eigen/Core>
#include <optional>

namespace doorsim::robot_model {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0.0;  ///< focal length, px
  double fy = 0.0;
  double cx = 0.0;  ///< principal point, px
  double cy = 0.0;

  /// Square pixels and a centred principal point, from the horizontal field of view.
  /// Invalid sizes or fields of view are an InputError.
  static CameraIntrinsics from_hfov(int width, int height, double hfov_rad);
  /// The Asus Xtion Pro Live depth camera: 640×480, 58° horizontal (≈45° vertical).
  static CameraIntrinsics xtion();

  double hfov_rad() const;
  double vfov_rad() const;

  /// Direction of the ray through pixel (u, v) in C, scaled so that z = 1.
  Eigen::Vector3d ray(double u, double v) const;
  /// Point in C at depth z (along the optical axis, m) through pixel (u, v).
  Eigen::Vector3d back_project(double u, double v, double depth_m) const;
  /// Pixel coordinates of a point in C; nullopt when the point is not in front of the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_C) const;
  /// True when (u, v) lies on the image (within the outer pixel edges).
  bool contains(double u, double v) const;
};

}  // namespace doorsim::robot_model
