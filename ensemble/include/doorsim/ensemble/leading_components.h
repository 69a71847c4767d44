#pragma once
// The leading principal axes of centred rows, without the full eigendecomposition: randomized
// subspace iteration (Halko, Martinsson & Tropp 2011, algorithm 4.4) with a Rayleigh–Ritz step.
// Session 13's profile of the default ensemble build: Eigen's full symmetric eigensolver on the
// 8,100 × 8,100 HOG covariance took about 4 of the build's 7 minutes, for the 471 axes it keeps.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace doorsim::ensemble {

struct LeadingComponents {
  cv::Mat axes;                   // k×D CV_32F, orthonormal rows, by decreasing variance
  std::vector<double> variances;  // the variance of the rows along each axis
  double total_variance = 0;      // of the rows, over every direction (the trace of their covariance)
};

/// The fewest axes that hold at least `fraction` (0 < fraction < 1) of the total variance of the
/// N×D CV_32F rows `centred` (each column with mean 0). The variances are exact for the axes
/// returned (their sum is the variance the projection keeps, never less than asked); the axes
/// are the top ones up to the iteration's accuracy, so their count can exceed the exact
/// eigenvector count slightly, never fall below it. Deterministic from `seed`, whatever the
/// thread count: the products are split into fixed column blocks.
LeadingComponents leading_components(const cv::Mat& centred, double fraction, std::uint64_t seed = 1);

}  // namespace doorsim::ensemble
