#pragma once
// Sim versus real on a flat surface: the plane in a box of a real sensor's depth image is fitted,
// the same plane (distance and normal in the camera frame) is rendered through a sensor profile,
// and both are measured the same way (plane_patch.h). The tool to calibrate a profile to a sensor.
#include <cstdint>
#include <opencv2/core.hpp>

#include "doorsim/robot_model/camera_intrinsics.h"
#include "doorsim/sim/plane_patch.h"
#include "doorsim/sim/sensor_profile.h"

namespace doorsim::sim {

struct SensorComparison {
  PlanePatch real;  ///< the real frame's box
  PlanePatch sim;   ///< the same box of the rendered plane
};

/// `real_depth_m`: CV_32FC1, m along z of C, NaN = no return, taken with intrinsics `k` (square
/// pixels, centred principal point: what the renderer reproduces). The plane is rendered as one
/// large wall, with the camera posed so that the wall is the fitted plane in C.
SensorComparison compare_plane_with_real(const cv::Mat& real_depth_m, const robot_model::CameraIntrinsics& k,
                                         const PixelBox& box, const SensorProfile& profile, std::uint64_t seed);

/// The focal length of an organized cloud from its own points (CV_32FC3 x y z in C, NaN = none):
/// least squares of u − cx on x/z and v − cy on y/z with the principal point at the image centre,
/// returned as square-pixel intrinsics of the image's size. An InputError naming `source` when
/// fewer than 1000 points are finite.
robot_model::CameraIntrinsics intrinsics_from_points(const cv::Mat& xyz, const std::string& source);

}  // namespace doorsim::sim
