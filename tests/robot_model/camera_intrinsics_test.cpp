#include "doorsim/robot_model/camera_intrinsics.h"

#include <gtest/gtest.h>

#include "doorsim/core/input_error.h"

namespace doorsim::robot_model {
namespace {

TEST(CameraIntrinsics, XtionDefaults) {
  const CameraIntrinsics k = CameraIntrinsics::xtion();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.hfov_rad() * 180.0 / M_PI, 58.0, 1e-9);
  EXPECT_NEAR(k.vfov_rad() * 180.0 / M_PI, 45.2, 0.1);  // the published 45 deg
  EXPECT_NEAR(k.fx, 577.3, 0.1);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(CameraIntrinsics, ProjectBackProjectRoundTrip) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(320, 240, 1.2);
  for (double u : {0.0, 17.25, 159.5, 319.0}) {
    for (double v : {0.0, 100.5, 239.0}) {
      for (double z : {0.5, 1.7, 3.5}) {
        const Eigen::Vector3d p = k.back_project(u, v, z);
        EXPECT_DOUBLE_EQ(p.z(), z);
        const auto uv = k.project(p);
        ASSERT_TRUE(uv.has_value());
        EXPECT_NEAR(uv->x(), u, 1e-9);
        EXPECT_NEAR(uv->y(), v, 1e-9);
      }
    }
  }
  EXPECT_FALSE(k.project({0.1, 0.1, -1.0}).has_value());
  EXPECT_FALSE(k.project({0.1, 0.1, 0.0}).has_value());
}

TEST(CameraIntrinsics, ImageEdgesMatchFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsics::xtion();
  // The outer edge of the last column is at half the field of view.
  const Eigen::Vector3d r = k.ray(k.width - 0.5, k.cy);
  EXPECT_NEAR(std::atan(r.x()), 0.5 * k.hfov_rad(), 1e-12);
  EXPECT_TRUE(k.contains(0, 0));
  EXPECT_FALSE(k.contains(640, 10));
}

TEST(CameraIntrinsics, BadValuesAreInputErrors) {
  EXPECT_THROW(CameraIntrinsics::from_hfov(0, 480, 1.0), InputError);
  EXPECT_THROW(CameraIntrinsics::from_hfov(640, 480, 0.0), InputError);
  EXPECT_THROW(CameraIntrinsics::from_hfov(640, 480, std::nan("")), InputError);
}

}  // namespace
}  // namespace doorsim::robot_model
