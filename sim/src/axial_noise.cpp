#include "axial_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {
namespace {

// Round to nearest (ties to even) in single precision without a libm call or SSE4.1: adding and
// subtracting 1.5·2²³ leaves no fraction bits for |x| < 2²². Disparities here are < 2¹³ subpixels.
inline float round_nearest(float x) {
  constexpr float kMagic = 0x1.8p23f;
  return (x + kMagic) - kMagic;
}

}  // namespace

AxialNoise::AxialNoise(const SensorProfile& profile, double fx_px)
    : p_(profile),
      fb_(static_cast<float>(fx_px * profile.baseline_m)),
      subpixel_(static_cast<float>(profile.disparity_subpixel)),
      inv_subpixel_(static_cast<float>(1.0 / profile.disparity_subpixel)),
      inv_subpixel_fb_(static_cast<float>(1.0 / (profile.disparity_subpixel * fx_px * profile.baseline_m))),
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
  const float step_scale = kQuantize ? inv_subpixel_fb_ : 0.0f;
  for (int u = 0; u < cols; ++u) {
    const float zu = z[u];
    const float inv_z = 1.0f / zu;
    float disparity = fb_ * inv_z;
    if constexpr (kNoise) {
      const float step = zu * zu * step_scale;
      const float sz = sz_to_disparity[u];
      const float var = sz * sz - step * step * (1.0f / 12.0f);
      disparity += std::sqrt(var > 0.0f ? var : 0.0f) * disparity * inv_z * unit[u];
    }
    if constexpr (kQuantize) disparity = round_nearest(disparity * subpixel_) * inv_subpixel_;
    sz_to_disparity[u] = disparity;
  }
}

}  // namespace doorsim::sim
