#include "doorsim/sim/sensor_profile.h"

#include <cmath>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"

namespace doorsim::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Reads the `enabled` flag of an effect section; an absent section means off.
bool section(const YamlNode& root, const char* key, std::initializer_list<const char*> keys) {
  if (!root.has(key)) return false;
  const YamlNode s = root[key];
  std::vector<std::string> allowed = {"enabled"};
  for (const char* k : keys) allowed.push_back(k);
  s.allow_only(allowed);
  return s.boolean_or("enabled", true);
}

}  // namespace

double SensorProfile::sigma_z(double z, double theta) const {
  double s = axial_a_m + axial_b_per_m * (z - axial_z0_m) * (z - axial_z0_m);
  if (theta > axial_grazing_from_rad) {
    const double t = std::min(theta, M_PI / 2 - 1e-3);
    s += axial_grazing_m / std::sqrt(z) * t * t / ((M_PI / 2 - t) * (M_PI / 2 - t));
  }
  return s;
}

double SensorProfile::sigma_lateral_px(double theta) const {
  const double t = std::min(theta, M_PI / 2 - 1e-3);
  return lateral_sigma0_px + lateral_slope_px * t / (M_PI / 2 - t);
}

double SensorProfile::depth_step(double z, double focal_px) const {
  return z * z / (disparity_subpixel * disparity_focal_px(focal_px) * baseline_m);
}

SensorProfile load_sensor_profile_file(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  if (!root.is_map()) root.fail("a sensor profile must be a YAML map");
  root.allow_only({"name", "range", "projector_shadow", "specular", "grazing", "thin", "axial_noise",
                   "lateral_noise", "quantization", "correlated_noise", "dark", "stereo"});
  SensorProfile p;
  p.name = root.string_or("name", file.stem().string());
  if ((p.range = section(root, "range", {"min_m", "max_m"}))) {
    const YamlNode s = root["range"];
    p.min_range_m = s.number_or("min_m", p.min_range_m, 0.05, 10.0);
    p.max_range_m = s.number_or("max_m", p.max_range_m, 0.1, 20.0);
    if (p.max_range_m <= p.min_range_m) s.fail_key("max_m", "must exceed min_m");
  }
  if ((p.projector_shadow = section(root, "projector_shadow", {"baseline_m"}))) {
    p.baseline_m = root["projector_shadow"].number_or("baseline_m", p.baseline_m, 0.01, 0.3);
  }
  if ((p.specular = section(root, "specular", {"chrome_cone_deg", "brushed_dropout_head_on", "brushed_dropout_grazing"}))) {
    const YamlNode s = root["specular"];
    p.chrome_cone_rad = s.number_or("chrome_cone_deg", p.chrome_cone_rad / kDeg, 0.0, 45.0) * kDeg;
    p.brushed_dropout_at_0 = s.number_or("brushed_dropout_head_on", p.brushed_dropout_at_0, 0.0, 1.0);
    p.brushed_dropout_at_90 = s.number_or("brushed_dropout_grazing", p.brushed_dropout_at_90, 0.0, 1.0);
  }
  if ((p.grazing = section(root, "grazing", {"max_angle_deg"}))) {
    p.max_incidence_rad = root["grazing"].number_or("max_angle_deg", p.max_incidence_rad / kDeg, 30.0, 90.0) * kDeg;
  }
  if ((p.thin = section(root, "thin", {"min_size_px"}))) {
    p.min_size_px = root["thin"].integer_or("min_size_px", p.min_size_px, 1, 5);
  }
  if ((p.axial_noise = section(root, "axial_noise", {"a_m", "b_per_m", "z0_m", "grazing_term_m", "grazing_from_deg"}))) {
    const YamlNode s = root["axial_noise"];
    p.axial_a_m = s.number_or("a_m", p.axial_a_m, 0.0, 0.1);
    p.axial_b_per_m = s.number_or("b_per_m", p.axial_b_per_m, 0.0, 0.1);
    p.axial_z0_m = s.number_or("z0_m", p.axial_z0_m, 0.0, 2.0);
    p.axial_grazing_m = s.number_or("grazing_term_m", p.axial_grazing_m, 0.0, 0.01);
    p.axial_grazing_from_rad = s.number_or("grazing_from_deg", p.axial_grazing_from_rad / kDeg, 0.0, 89.0) * kDeg;
  }
  if ((p.lateral_noise = section(root, "lateral_noise", {"sigma0_px", "slope_px", "edge_jump_m"}))) {
    const YamlNode s = root["lateral_noise"];
    p.lateral_sigma0_px = s.number_or("sigma0_px", p.lateral_sigma0_px, 0.0, 5.0);
    p.lateral_slope_px = s.number_or("slope_px", p.lateral_slope_px, 0.0, 1.0);
    p.edge_jump_m = s.number_or("edge_jump_m", p.edge_jump_m, 0.001, 1.0);
  }
  if ((p.quantization = section(root, "quantization", {"subpixel"}))) {
    p.disparity_subpixel = root["quantization"].integer_or("subpixel", p.disparity_subpixel, 1, 64);
  }
  p.correlated_noise = section(root, "correlated_noise", {"row_pole", "row_passes", "col_pole", "col_passes",
                                                           "target_lags_px", "target_rows", "target_cols"});
  if (root.has("correlated_noise")) {
    // The targets are read even when the effect is off: sensor-check then shows what white noise
    // gives against them.
    const YamlNode s = root["correlated_noise"];
    p.row_pole = s.number_or("row_pole", p.row_pole, 0.0, 0.98);
    p.row_passes = s.integer_or("row_passes", p.row_passes, 1, 4);
    p.col_pole = s.number_or("col_pole", p.col_pole, 0.0, 0.98);
    p.col_passes = s.integer_or("col_passes", p.col_passes, 1, 4);
    if (s.has("target_lags_px")) {
      const YamlNode lags = s["target_lags_px"];
      if (!lags.is_sequence() || lags.size() == 0 || lags.size() > 16) s.fail_key("target_lags_px", "must be a list of 1-16 lags");
      for (std::size_t i = 0; i < lags.size(); ++i) p.target_lags_px.push_back(static_cast<int>(lags.at(i).as_number(1, 64)));
      const std::vector<double> none(p.target_lags_px.size(), 0.0);
      p.target_row_autocorr = s.numbers_or("target_rows", none, -1.0, 1.0);
      p.target_col_autocorr = s.numbers_or("target_cols", none, -1.0, 1.0);
    }
  }
  if ((p.dark = section(root, "dark", {"albedo", "min_signal"}))) {
    const YamlNode s = root["dark"];
    p.dark_albedo = s.number_or("albedo", p.dark_albedo, 0.0, 1.0);
    p.min_signal = s.number_or("min_signal", p.min_signal, 0.0, 10.0);
  }
  // The disparity model needs a baseline even when shadows are off.
  if ((p.quantization || p.axial_noise) && root.has("projector_shadow") &&
      root["projector_shadow"].has("baseline_m")) {
    p.baseline_m = root["projector_shadow"].number("baseline_m", 0.01, 0.3);
  }
  if ((p.stereo = section(root, "stereo", {"baseline_m", "focal_px", "subpixel_rms_px"}))) {
    const YamlNode s = root["stereo"];
    if (p.projector_shadow) s.fail_key("enabled", "stereo has no projector shadow: disable projector_shadow");
    p.baseline_m = s.number("baseline_m", 0.01, 0.3);
    p.stereo_focal_px = s.number("focal_px", 50.0, 5000.0);
    p.stereo_subpixel_rms_px = s.number("subpixel_rms_px", 0.0, 2.0);
    if (p.axial_noise) {
      const YamlNode a = root["axial_noise"];
      for (const char* key : {"a_m", "b_per_m", "z0_m"}) {
        if (a.has(key)) a.fail_key(key, "stereo's σz is subpixel_rms_px · z² / (focal_px · baseline_m): leave it out");
      }
      p.axial_a_m = 0.0;
      p.axial_b_per_m = p.stereo_subpixel_rms_px / (p.stereo_focal_px * p.baseline_m);
      p.axial_z0_m = 0.0;
    }
  }
  return p;
}

std::filesystem::path sensor_profile_path(const std::string& name_or_file) {
  const std::filesystem::path p(name_or_file);
  if (p.extension() == ".yaml" || p.extension() == ".yml" || name_or_file.find('/') != std::string::npos) return p;
  const auto file = data_dir() / "sim" / "profiles" / (name_or_file + ".yaml");
  std::error_code ec;  // a name too long for a file name is no such profile, not a filesystem_error
  if (name_or_file.empty() || !std::filesystem::exists(file, ec)) {
    throw InputError("--sensor", "profile", "'" + name_or_file + "'",
                     "unknown sensor profile (shipped: xtion, kinect_v1, realsense_d435, ideal; or a path to a profile YAML)");
  }
  return file;
}

SensorProfile load_sensor_profile(const std::string& name_or_file) {
  return load_sensor_profile_file(sensor_profile_path(name_or_file));
}

}  // namespace doorsim::sim
