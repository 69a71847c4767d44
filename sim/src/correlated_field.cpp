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

void CorrelatedField::generate(int height, int width,
                               const std::function<std::pair<float, float>(std::uint64_t)>& white, cv::Mat& field) {
  const int H = height + 2 * pad_v_, W = width + 2 * pad_u_;
  padded_.create(H, W, CV_32FC1);
  // White noise, two normals per counter.
  float* all = padded_.ptr<float>(0);
  const std::size_t n = static_cast<std::size_t>(H) * W;
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    const auto [a, b] = white(i / 2);
    all[i] = a;
    all[i + 1] = b;
  }
  if (n % 2) all[n - 1] = white(n / 2).first;

  // Along rows (u), each row on its own: a dependency chain per row.
  const float ar = static_cast<float>(rows_.pole);
  if (ar > 0.0f) {
    for (int v = 0; v < H; ++v) {
      float* r = padded_.ptr<float>(v);
      for (int p = 0; p < rows_.passes; ++p) {
        if (p % 2 == 0) {
          for (int u = 1; u < W; ++u) r[u] += ar * r[u - 1];
        } else {
          for (int u = W - 2; u >= 0; --u) r[u] += ar * r[u + 1];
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
