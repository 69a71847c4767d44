#pragma once
// A stationary, unit-variance Gaussian random field on the image grid whose autocorrelation is
// separable (rows × columns), made from per-pixel white noise by first-order recursive filters:
// along each direction y[n] = a·y[n−1] + x[n], run `passes` times, alternating forward and
// backward (1 pass: exponential autocorrelation a^|k|; 2 passes: a symmetric, smoother kernel,
// (1 + |k|(1 − a²)/(1 + a²))·a^|k|). O(pixels) whatever the correlation length.
//
// The grid is generated with a margin on every side as long as the filter's memory, so the
// image's pixels are all stationary (the margin is discarded), and scaled by the filter's exact
// white-noise gain so each pixel has unit variance.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace doorsim::sim {

struct RecursiveFilter1D {
  double pole = 0.0;  ///< a in [0, 1): 0 is no correlation
  int passes = 1;     ///< 1–4

  /// Autocorrelation of the filtered white noise at `lag` (≥ 0), from the filter's impulse response.
  double autocorrelation(int lag) const;
  /// Σ h² of the impulse response: the variance of filtered unit white noise.
  double white_gain() const;
  /// Pixels after which the impulse response has decayed below 1e-3 of its peak.
  int memory_px() const;
  /// The impulse response (long enough to be complete), centred at index memory_px().
  std::vector<double> impulse_response() const;
};

class CorrelatedField {
 public:
  CorrelatedField(RecursiveFilter1D rows, RecursiveFilter1D cols);
  /// Fills `field` (CV_32FC1, height × width) with the field for `white`, a callable that writes
  /// four independent standard normals for a counter (the padded grid's pixel index / 4) into
  /// its float[4] argument: pure in the counter, so the field is a pure function of it too.
  template <class White>
  void generate(int height, int width, const White& white, cv::Mat& field) {
    const int H = height + 2 * pad_v_, W = width + 2 * pad_u_;
    padded_.create(H, W, CV_32FC1);
    float* all = padded_.ptr<float>(0);  // continuous: create() allocates one block
    const std::size_t n = static_cast<std::size_t>(H) * W;
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) white(i / 4, all + i);
    if (i < n) {
      float last[4];
      white(i / 4, last);
      for (std::size_t j = 0; i + j < n; ++j) all[i + j] = last[j];
    }
    filter_and_crop(height, width, field);
  }

 private:
  void filter_and_crop(int height, int width, cv::Mat& field);

  RecursiveFilter1D rows_, cols_;  // rows_: along a row (u); cols_: along a column (v)
  int pad_u_ = 0, pad_v_ = 0;
  float scale_ = 1.0f;
  cv::Mat padded_;
};

}  // namespace doorsim::sim
