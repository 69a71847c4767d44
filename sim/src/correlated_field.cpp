#include "correlated_field.h"

#include <algorithm>
#include <cmath>

namespace doorsim::sim {

int RecursiveFilter1D::memory_px() const {
  if (pole <= 0.0) return 0;
  // a^n < 1e-3 per pass, and each further pass lengthens the tail by about as much again.
  const int one = static_cast<int>(std::ceil(std::log(1e-3) / std::log(pole)));
  return std::min(256, one * std::max(1, passes));
}

std::vector<double> RecursiveFilter1D::impulse_response() const {
  const int m = memory_px();
  std::vector<double> h(2 * m + 1, 0.0);
  h[m] = 1.0;
  for (int p = 0; p < passes && pole > 0.0; ++p) {
    if (p % 2 == 0) {
      for (std::size_t i = 1; i < h.size(); ++i) h[i] += pole * h[i - 1];
    } else {
      for (std::size_t i = h.size() - 1; i-- > 0;) h[i] += pole * h[i + 1];
    }
  }
  return h;
}

double RecursiveFilter1D::white_gain() const {
  double g = 0.0;
  for (double x : impulse_response()) g += x * x;
  return g;
}

double RecursiveFilter1D::autocorrelation(int lag) const {
  const std::vector<double> h = impulse_response();
  double s0 = 0.0, sk = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    s0 += h[i] * h[i];
    if (i + lag < h.size()) sk += h[i] * h[i + lag];
  }
  return s0 > 0.0 ? sk / s0 : 0.0;
}

CorrelatedField::CorrelatedField(RecursiveFilter1D rows, RecursiveFilter1D cols)
    : rows_(rows), cols_(cols), pad_u_(rows.memory_px()), pad_v_(cols.memory_px()) {
  scale_ = static_cast<float>(1.0 / std::sqrt(rows_.white_gain() * cols_.white_gain()));
}

void CorrelatedField::filter_and_crop(int height, int width, cv::Mat& field) {
  const int H = padded_.rows, W = padded_.cols;
  // Along rows (u): a dependency chain per row, so eight rows advance together (independent
  // chains keep the FPU busy; each row's arithmetic, and so the result, is unchanged).
  const float ar = static_cast<float>(rows_.pole);
  if (ar > 0.0f) {
    constexpr int kLanes = 8;
    for (int v0 = 0; v0 < H; v0 += kLanes) {
      const int lanes = std::min(kLanes, H - v0);
      float* r[kLanes];
      for (int j = 0; j < lanes; ++j) r[j] = padded_.ptr<float>(v0 + j);
      for (int p = 0; p < rows_.passes; ++p) {
        if (lanes == kLanes) {
          if (p % 2 == 0) {
            for (int u = 1; u < W; ++u)
              for (int j = 0; j < kLanes; ++j) r[j][u] += ar * r[j][u - 1];
          } else {
            for (int u = W - 2; u >= 0; --u)
              for (int j = 0; j < kLanes; ++j) r[j][u] += ar * r[j][u + 1];
          }
        } else {
          for (int j = 0; j < lanes; ++j) {
            if (p % 2 == 0) {
              for (int u = 1; u < W; ++u) r[j][u] += ar * r[j][u - 1];
            } else {
              for (int u = W - 2; u >= 0; --u) r[j][u] += ar * r[j][u + 1];
            }
          }
        }
      }
    }
  }
  // Along columns (v): whole rows at a time, which vectorizes across u.
  const float ac = static_cast<float>(cols_.pole);
  if (ac > 0.0f) {
    for (int p = 0; p < cols_.passes; ++p) {
      if (p % 2 == 0) {
        for (int v = 1; v < H; ++v) {
          const float* prev = padded_.ptr<float>(v - 1);
          float* r = padded_.ptr<float>(v);
          for (int u = 0; u < W; ++u) r[u] += ac * prev[u];
        }
      } else {
        for (int v = H - 2; v >= 0; --v) {
          const float* next = padded_.ptr<float>(v + 1);
          float* r = padded_.ptr<float>(v);
          for (int u = 0; u < W; ++u) r[u] += ac * next[u];
        }
      }
    }
  }
  field.create(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v) {
    const float* src = padded_.ptr<float>(v + pad_v_) + pad_u_;
    float* dst = field.ptr<float>(v);
    for (int u = 0; u < width; ++u) dst[u] = src[u] * scale_;
  }
}

}  // namespace doorsim::sim
