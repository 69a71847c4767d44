#pragma once
// What a depth sensor's noise looks like on a flat surface: fit a plane to a box of a depth image,
// take the residual, and measure its spread, its autocorrelation along rows and columns, the
// depth quantization and the share of pixels without return. The same measurement runs on a real
// sensor's frame and on a rendered one (sensor-check, sensor-compare), so they can be compared.
#include <Eigen/Core>
#include <vector>
#include <opencv2/core.hpp>

#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::sim {

/// A pixel box, corners inclusive: columns u0..u1, rows v0..v1.
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

/// The lags (px) the real Kinect's autocorrelation was measured at (issue 18).
const std::vector<int>& standard_lags_px();

struct PlanePatch {
  int pixels = 0;                 ///< in the box
  int returns = 0;                ///< with depth
  double no_return_fraction = 0;  ///< 1 − returns / pixels
  /// The fitted plane in C: n_C · p = distance_m, n_C a unit vector pointing away from the camera.
  Eigen::Vector3d n_C = Eigen::Vector3d::UnitZ();
  double distance_m = 0.0;
  double mean_depth_m = 0.0;   ///< mean depth (z of C) of the returns
  double incidence_rad = 0.0;  ///< angle between the plane normal and the ray through the box centre
  double sigma_m = 0.0;        ///< standard deviation of the depth residual (along z of C)
  /// The same residual measured along the plane's normal (distance to the plane): σ·|n·ray|
  /// per pixel, ray scaled to z = 1. Smaller than sigma_m on a slanted plane.
  double sigma_normal_m = 0.0;
  std::vector<int> lags_px;
  /// Normalized autocorrelation of the residual at each lag, along a row (u) and a column (v);
  /// NaN where no pair of returns is that far apart.
  std::vector<double> row_autocorr, col_autocorr;
  /// Smallest gap between adjacent depth levels that at least two returns take (the depth
  /// quantization near the nearest part of the box); NaN with fewer than two levels.
  double smallest_step_m = 0.0;
};

/// Measures `box` of `depth_m` (CV_32FC1, m, NaN = no return). The plane is fitted in inverse
/// depth, where a plane is exactly linear in (u, v) — 1/z = α + βu + γv (disparity is linear in
/// it too) — by least squares over the returns; the residual is z − 1/(α + βu + γv). An
/// InputError when the box is off the image or has fewer than 100 returns.
PlanePatch measure_plane_patch(const cv::Mat& depth_m, const robot_model::CameraIntrinsics& k, const PixelBox& box,
                               const std::vector<int>& lags_px = standard_lags_px());

/// Autocorrelation of `values` (CV_32FC1 or CV_64FC1, NaN = missing) along rows (dv = 0) or columns
/// (du = 0) at lag (du, dv), after subtracting the mean of the finite values; NaN without pairs.
double autocorrelation(const cv::Mat& values, int du, int dv);

}  // namespace doorsim::sim
