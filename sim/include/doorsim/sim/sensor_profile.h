#pragma once
// Parameters of the structured-light depth sensor model (see sim/profiles/*.yaml for the shipped
// profiles and the published figures each number comes from). Lengths in m, angles in rad.
#include <filesystem>
#include <string>
#include <vector>

namespace doorsim::sim {

struct SensorProfile {
  std::string name = "ideal";

  bool range = false;
  double min_range_m = 0.5;  ///< no return nearer than this (depth along the optical axis)
  double max_range_m = 3.5;  ///< nor farther

  bool projector_shadow = false;
  double baseline_m = 0.075;  ///< projector P (stereo: the right imager) sits at +baseline along x of C

  /// Active stereo (Intel RealSense D4xx) instead of structured light: depth is referenced to the
  /// left imager (C) and matched in the right one at +baseline along x of C. A point the right
  /// imager cannot see (behind a near object's left edge, or left of its field of view: a band
  /// of f·b/z columns at the image's left edge) has no match and returns nothing (Dropout
  /// kShadow); the emitter only adds texture, so it casts no shadow of its own. The depth error
  /// is the matcher's subpixel error: σz = subpixel_rms · z² / (focal · baseline) (it replaces
  /// axial_noise's a + b (z − z0)²), with the sensor's own focal length, not the render's.
  bool stereo = false;
  double stereo_focal_px = 383.0;       ///< the sensor's focal length at its depth resolution, px
  double stereo_subpixel_rms_px = 0.08; ///< RMS disparity error of the matcher, px

  bool specular = false;
  double chrome_cone_rad = 0.105;        ///< chrome returns only within this angle of the mirror direction
  double brushed_dropout_at_0 = 0.05;    ///< brushed metal dropout probability seen head-on
  double brushed_dropout_at_90 = 0.9;    ///< … and at grazing incidence (quadratic in between)

  bool grazing = false;
  double max_incidence_rad = 1.396;  ///< no return beyond this angle between normal and ray

  bool thin = false;
  int min_size_px = 2;  ///< parts narrower than this in the image return nothing

  bool axial_noise = false;
  double axial_a_m = 0.0012;        ///< σz = a + b (z − z0)² …
  double axial_b_per_m = 0.0019;
  double axial_z0_m = 0.4;
  double axial_grazing_m = 0.0001;  ///< … + g/√z · θ²/(π/2 − θ)² beyond grazing_from
  double axial_grazing_from_rad = 1.047;

  bool lateral_noise = false;
  double lateral_sigma0_px = 0.8;  ///< σL = s0 + s1 θ/(π/2 − θ), px, at depth edges
  double lateral_slope_px = 0.035;
  double edge_jump_m = 0.02;       ///< a depth step bigger than this between neighbours is an edge

  bool quantization = false;
  int disparity_subpixel = 8;  ///< disparity resolved to 1/subpixel px

  /// Spatially correlated axial noise: the disparity error is a unit-variance random field (made
  /// by recursive filters along rows and columns, see correlated_field.h) scaled per pixel by the
  /// σz above, instead of white noise. The correlation window is fixed in pixels on the sensor's
  /// matching, so the field's correlation is in pixels and does not change with depth.
  bool correlated_noise = false;
  double row_pole = 0.0;  ///< recursive filter pole along a row (u) …
  int row_passes = 1;     ///< … and its passes (1 exponential, 2 smoother)
  double col_pole = 0.0;  ///< the same along a column (v)
  int col_passes = 1;
  /// Targets the field is fitted to: autocorrelation of a plane patch's residual (measured on a
  /// real sensor) at these lags, px, along rows and along columns. Checked by sensor-check.
  std::vector<int> target_lags_px;
  std::vector<double> target_row_autocorr, target_col_autocorr;

  /// Low-albedo (Material::kDark) surfaces: the pattern's signal ∝ albedo·cosθ/z² (Lambertian
  /// surface lit by the projector; z in m) must reach min_signal, else no return. Between
  /// ½ and 1½ × min_signal a pixel returns with a probability growing linearly (fraying).
  bool dark = false;
  double dark_albedo = 0.05;
  double min_signal = 0.0125;

  /// Published total axial standard deviation σz(z, θ), m (Nguyen et al. 2012).
  double sigma_z(double z_m, double theta_rad) const;
  /// Published lateral standard deviation σL(θ), px.
  double sigma_lateral_px(double theta_rad) const;
  /// Depth step between adjacent disparity levels at depth z: z² / (subpixel · f · b), m; for
  /// stereo with the sensor's own focal length (stereo_focal_px) whatever `focal_px` is.
  double depth_step(double z_m, double focal_px) const;
  /// The focal length the disparity is computed with: stereo_focal_px for stereo, else `render_px`.
  double disparity_focal_px(double render_px) const { return stereo ? stereo_focal_px : render_px; }
};

/// A shipped profile by name (xtion, kinect_v1, realsense_d435, ideal) or a path to a profile YAML. Unknown names,
/// unknown keys and out-of-range values are InputErrors naming the file and key.
SensorProfile load_sensor_profile(const std::string& name_or_file);
/// The file a profile name or path reads (what a resumed record's fingerprint hashes); unknown
/// names are InputErrors as above.
std::filesystem::path sensor_profile_path(const std::string& name_or_file);
/// Parses a profile YAML file.
SensorProfile load_sensor_profile_file(const std::filesystem::path& file);

}  // namespace doorsim::sim
