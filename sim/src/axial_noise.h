// Axial noise and disparity quantization on one row of depth, in the disparity domain d = f·b/z
// (stage 6 of the sensor model). Split out of SensorModel::apply so its inner loop has no branch
// and no call: the compiler vectorizes it (it was 40% of the model's time). Its results
// are the scalar loop's to the bit.
#pragma once

#include "doorsim/sim/sensor_profile.h"

namespace doorsim::sim {

class AxialNoise {
 public:
  AxialNoise(const SensorProfile& profile, double fx_px);
  // depth_m: the row's depth (NaN = no return), replaced by the measured depth; dropout: set to
  // kRange where the noisy disparity is not positive; cos_theta: incidence cosines (NaN where
  // unknown); unit: one standard normal per pixel (unused without axial noise); sigma_m: scratch
  // of `cols` floats.
  void apply_row(float* depth_m, unsigned char* dropout, const float* cos_theta, const float* unit, float* sigma_m,
                 int cols) const;

 private:
  // The noisy, quantized disparity per pixel, written over sz_to_disparity (σz in, px out).
  template <bool kNoise, bool kQuantize>
  void disparities(const float* z, float* sz_to_disparity, const float* unit, int cols) const;

  const SensorProfile& p_;
  float fb_, subpixel_, a_, b_, z0_, cos_grazing_term_;
};

}  // namespace doorsim::sim
