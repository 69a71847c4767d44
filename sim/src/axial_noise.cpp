#include "axial_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {
namespace {

// floor(x + ½) in single precision without a libm call or SSE4.1, exactly as the scalar model
// rounded (static_cast<int>(x + 1048576.5) − 1048576 on the float widened to double): for
// |x| < 2²¹, x + ½ is exact in float, and adding and subtracting 1.5·2²³ rounds it to the
// nearest integer (ties to even), one too high when that is above it. Disparities here are
// < 2¹³ subpixels.
inline float round_half_up(float x) {
  constexpr float kMagic = 0x1.8p23f;
  const float y = x + 0.5f;
  const float nearest = (y + kMagic) - kMagic;
  return nearest - static_cast<float>(nearest > y);
}

}  // namespace

AxialNoise::AxialNoise(const SensorProfile& profile, double fx_px)
    : p_(profile),
      fb_(static_cast<float>(fx_px * profile.baseline_m)),
      subpixel_(static_cast<float>(profile.disparity_subpixel)),
      a_(static_cast<float>(profile.axial_a_m)),
      b_(static_cast<float>(profile.axial_b_per_m)),
      z0_(static_cast<float>(profile.axial_z0_m)),
      cos_grazing_term_(static_cast<float>(std::cos(profile.axial_grazing_from_rad))) {}

void AxialNoise::apply_row(float* z, unsigned char* d, const float* c, const float* unit, float* sz, int cols) const {
  const bool noise = p_.axial_noise, quantize = p_.quantization;
  if (noise) {
    // σz(z, θ): the polynomial everywhere, then the full model (its grazing term needs an acos)
    // on the few pixels beyond grazing_from.
    for (int u = 0; u < cols; ++u) sz[u] = a_ + b_ * (z[u] - z0_) * (z[u] - z0_);
    for (int u = 0; u < cols; ++u) {
      if (c[u] < cos_grazing_term_ && std::isfinite(z[u])) {
        sz[u] = static_cast<float>(p_.sigma_z(z[u], std::acos(std::clamp(static_cast<double>(c[u]), 0.0, 1.0))));
      }
    }
  }
  // Noise and quantization together have the published σz (Sheppard's correction: quantization
  // adds Δz²/12 of variance). NaN (no return) flows through every step and stays NaN.
  if (noise && quantize) {
    disparities<true, true>(z, sz, unit, cols);
  } else if (noise) {
    disparities<true, false>(z, sz, unit, cols);
  } else {
    disparities<false, true>(z, sz, unit, cols);
  }
  // sz now holds the disparities; back to depth, a non-positive disparity being out of range.
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int u = 0; u < cols; ++u) {
    const float disparity = sz[u];
    d[u] = z[u] == z[u] && !(disparity > 0.0f) ? static_cast<unsigned char>(Dropout::kRange) : d[u];
  }
  for (int u = 0; u < cols; ++u) {
    const float z_m = fb_ / sz[u];  // unconditionally, so the select below is branch-free
    z[u] = sz[u] > 0.0f ? z_m : kNaN;
  }
}

template <bool kNoise, bool kQuantize>
void AxialNoise::disparities(const float* z, float* sz_to_disparity, const float* unit, int cols) const {
  // Every operation as the scalar model did it, in the same order, so that the depths are the
  // same to the bit (divisions included: vectorized, they cost little).
  // Three loops (the noise's σ, the noisy disparity, the rounding): in one, GCC 12 gives up
  // vectorizing it.
  const float subpixel_fb = subpixel_ * fb_;
  if constexpr (kNoise) {
    for (int u = 0; u < cols; ++u) {
      const float zu = z[u];
      const float step = kQuantize ? zu * zu / subpixel_fb : 0.0f;
      const float sz = sz_to_disparity[u];
      const float var = sz * sz - step * step * (1.0f / 12.0f);
      sz_to_disparity[u] = std::sqrt(var > 0.0f ? var : 0.0f);
    }
  }
  for (int u = 0; u < cols; ++u) {
    const float zu = z[u];
    const float inv_z = 1.0f / zu;
    float disparity = fb_ * inv_z;
    if constexpr (kNoise) disparity += sz_to_disparity[u] * disparity * inv_z * unit[u];
    sz_to_disparity[u] = disparity;
  }
  if constexpr (kQuantize) {
    for (int u = 0; u < cols; ++u) sz_to_disparity[u] = round_half_up(sz_to_disparity[u] * subpixel_) / subpixel_;
  }
}

}  // namespace doorsim::sim
