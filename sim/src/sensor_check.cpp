#include "doorsim/sim/sensor_check.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "doorsim/scenes/scene_builder.h"
#include "doorsim/sim/plane_patch.h"
#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {
namespace {

using robot_model::CameraIntrinsics;

// Camera optical frame looking along `forward` (horizontal) from `p_W`, x right, y down.
Eigen::Isometry3d camera_looking(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d y(0, 0, -1);
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p_W;
  return X;
}

struct Rendered {
  RenderImages ideal;
  SensorOutput sensed;
  std::shared_ptr<const SceneModel> scene;
};

Rendered render(const scenes::SceneBuild& build, const Eigen::Isometry3d& X_WC, const SensorProfile& profile,
                std::uint64_t seed) {
  Rendered r;
  r.scene = SceneModel::compile(build, CameraIntrinsics::xtion());
  Renderer renderer(r.scene);
  r.ideal = renderer.render(X_WC, false);
  SensorModel model(profile);
  r.sensed = model.apply(r.ideal, X_WC, renderer, seed);
  return r;
}

scenes::SceneBuild wall_scene() {
  return scenes::build_scene(scenes::parse_scene_spec("family: calibration\nwall: {width: 10, height: 5}\n",
                                                      "calibration wall"));
}

CheckRow row(std::string check, std::string unit, double expected, double measured, std::string tol, bool pass) {
  return {std::move(check), std::move(unit), expected, measured, std::move(tol), pass};
}

// Sum of the autocorrelation of `e` along one direction over lags 1, 2, … up to its first
// non-positive value (beyond, the estimate is noise): Σ_{k≥1} ρ(k).
double autocorrelation_sum(const cv::Mat& e, bool along_rows) {
  double sum = 0.0;
  for (int lag = 1; lag <= 40; ++lag) {
    const double rho = along_rows ? autocorrelation(e, lag, 0) : autocorrelation(e, 0, lag);
    if (!(rho > 0.0)) break;
    sum += rho;
  }
  return sum;
}

void wall_noise(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  const auto k = CameraIntrinsics::xtion();
  for (double z : {1.0, 2.0, 3.0}) {
    const Rendered r = render(wall_scene(), camera_looking({z, 0, 1.5}, {-1, 0, 0}), p, seed);
    double sum = 0, sum2 = 0;
    int n = 0;
    std::map<float, int> levels;
    cv::Mat error(k.height, k.width, CV_32FC1, std::numeric_limits<float>::quiet_NaN());
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const float zi = r.ideal.depth_m.at<float>(v, u), zs = r.sensed.depth_m.at<float>(v, u);
        if (!std::isfinite(zs) || !std::isfinite(zi)) continue;
        const double e = zs - zi;
        error.at<float>(v, u) = static_cast<float>(e);
        sum += e;
        sum2 += e * e;
        ++n;
        if (std::abs(u - k.cx) < 100 && std::abs(v - k.cy) < 100) levels[zs]++;
      }
    }
    const double mean = n ? sum / n : 0.0;
    const double sd = n > 1 ? std::sqrt(std::max(0.0, sum2 / n - mean * mean)) : 0.0;
    const double published = p.sigma_z(z, 0.0);
    rows.push_back(row(fmt::format("sigma_z, wall at {:.1f} m", z), "mm", published * 1e3, sd * 1e3, "±15%",
                       std::abs(sd / published - 1.0) <= 0.15));
    // The mean error against its own standard error: neighbouring errors are correlated, so the
    // image holds fewer independent samples than pixels — N_eff = N / ((1 + 2Σρ_row)(1 + 2Σρ_col))
    // for a separable correlation. Three standard errors: a 0.3% false-alarm rate.
    const double inflation = (1.0 + 2.0 * autocorrelation_sum(error, true)) * (1.0 + 2.0 * autocorrelation_sum(error, false));
    const double n_eff = n / std::max(1.0, inflation);
    const double se = n_eff > 1 ? sd / std::sqrt(n_eff) : 0.0;
    rows.push_back(row(fmt::format("mean error, wall at {:.1f} m", z), "mm", 0.0, mean * 1e3,
                       fmt::format("±3 SE ({:.3f} mm, N_eff {:.0f})", 3e3 * se, n_eff),
                       n > 0 && std::abs(mean) <= 3 * se));
    if (z == 2.0) {
      // Adjacent populated depth levels: the disparity quantization step.
      std::vector<float> values;
      for (const auto& [value, count] : levels) {
        if (count >= 20) values.push_back(value);
      }
      std::vector<double> steps;
      for (std::size_t i = 1; i < values.size(); ++i) steps.push_back(values[i] - values[i - 1]);
      double step = 0.0;
      if (!steps.empty()) {
        std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
        step = steps[steps.size() / 2];
      }
      const double published_step = p.depth_step(z, k.fx);
      rows.push_back(row("quantization step at 2.0 m", "mm", published_step * 1e3, step * 1e3, "±10%",
                         std::abs(step / published_step - 1.0) <= 0.10));
    }
  }
}

// Autocorrelation of the noise on a wall at 1.3 m (the real Kinect floor patch's distance),
// measured as on the real frame: boxes of the real patch's size (101 × 81 px), plane fitted,
// residual, normalized autocorrelation; averaged over a grid of 30 such boxes tiling the image,
// so the rendered side's own sampling error is small against the ±0.1 tolerance.
void wall_autocorrelation(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  if (p.target_lags_px.empty()) return;
  const auto k = CameraIntrinsics::xtion();
  const Rendered r = render(wall_scene(), camera_looking({1.3, 0, 1.5}, {-1, 0, 0}), p, seed);
  const std::size_t nl = p.target_lags_px.size();
  std::vector<double> row_sum(nl, 0.0), col_sum(nl, 0.0);
  std::vector<int> row_n(nl, 0), col_n(nl, 0);
  for (int v0 = 0; v0 + 81 <= k.height; v0 += 96) {
    for (int u0 = 0; u0 + 101 <= k.width; u0 += 106) {
      PlanePatch patch;
      try {
        patch = measure_plane_patch(r.sensed.depth_m, k, {u0, v0, u0 + 100, v0 + 80}, p.target_lags_px);
      } catch (const std::exception&) {
        continue;  // too few returns in this box
      }
      for (std::size_t i = 0; i < nl; ++i) {
        if (std::isfinite(patch.row_autocorr[i])) row_sum[i] += patch.row_autocorr[i], ++row_n[i];
        if (std::isfinite(patch.col_autocorr[i])) col_sum[i] += patch.col_autocorr[i], ++col_n[i];
      }
    }
  }
  for (int along_rows = 1; along_rows >= 0; --along_rows) {
    for (std::size_t i = 0; i < nl; ++i) {
      const double target = along_rows ? p.target_row_autocorr[i] : p.target_col_autocorr[i];
      const int n = along_rows ? row_n[i] : col_n[i];
      const double measured = n ? (along_rows ? row_sum[i] : col_sum[i]) / n : 0.0;
      rows.push_back(row(fmt::format("noise autocorrelation along a {} at {} px, wall 1.3 m", along_rows ? "row" : "column",
                                     p.target_lags_px[i]),
                         "", target, measured, "±0.10", n > 0 && std::abs(measured - target) <= 0.10));
    }
  }
}

void box_shadow(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  const auto k = CameraIntrinsics::xtion();
  scenes::SceneBuild build = wall_scene();
  const double z_fg = 1.0, z_bg = 1.5;
  scenes::GeomSpec box;
  box.name = "calibration_box";
  box.shape = scenes::GeomShape::kBox;
  box.size = {0.1, 0.15, 0.15};
  box.X_WG.translation() = Eigen::Vector3d(z_bg - z_fg - 0.1, 0.0, 1.5);
  box.rgba = {0.8, 0.3, 0.3, 1};
  box.cls = scenes::SemanticClass::kWall;
  build.geoms.push_back(box);
  build.truth.geoms.push_back({box.name, box.cls, box.material, -1});
  const Rendered r = render(build, camera_looking({z_bg, 0, 1.5}, {-1, 0, 0}), p, seed);
  // Per row crossing the box: dropouts between the box's image edge and the lit wall, each side.
  std::vector<int> left, right;
  for (int v = 0; v < k.height; ++v) {
    int first = -1, last = -1;
    for (int u = 0; u < k.width; ++u) {
      if (r.scene->geom_class(r.ideal.geom_id.at<int>(v, u)) == scenes::SemanticClass::kWall &&
          r.scene->truth_index(r.ideal.geom_id.at<int>(v, u)) == static_cast<int>(build.geoms.size()) - 1) {
        if (first < 0) first = u;
        last = u;
      }
    }
    if (first < 0 || std::abs(v - k.cy) > 60) continue;  // rows through the middle of the box
    // Count the no-return pixels in a window beside each edge of the box: lateral jitter swaps
    // pixels across the band's borders in both directions, so the count stays unbiased.
    int nl = 0, nr = 0;
    for (int u = std::max(0, first - 40); u < first; ++u) nl += std::isfinite(r.sensed.depth_m.at<float>(v, u)) ? 0 : 1;
    for (int u = last + 1; u <= std::min(k.width - 1, last + 40); ++u) nr += std::isfinite(r.sensed.depth_m.at<float>(v, u)) ? 0 : 1;
    left.push_back(nl);
    right.push_back(nr);
  }
  auto median = [](std::vector<int> x) {
    if (x.empty()) return 0.0;
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return static_cast<double>(x[x.size() / 2]);
  };
  const double expected = k.fx * p.baseline_m * (1.0 / z_fg - 1.0 / z_bg);
  const double wl = median(left), wr = median(right);
  rows.push_back(row("shadow band width, box 1.0 m before wall 1.5 m", "px", expected, wl, "±1 px",
                     std::abs(wl - expected) <= 1.0));
  rows.push_back(row("shadow on the side towards the projector", "px", 0.0, wr, "<= 1 px", wr <= 1.0));
}

// Stereo only: the right imager does not see the left image's leftmost f·b/z columns, so a wall
// fills the image except for that band ([TUN]'s "invalid depth band"), here at 1.5 m.
void stereo_edge_band(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  if (!p.stereo) return;
  const auto k = CameraIntrinsics::xtion();
  const double z = 1.5;
  const Rendered r = render(wall_scene(), camera_looking({z, 0, 1.5}, {-1, 0, 0}), p, seed);
  std::vector<int> widths;
  for (int v = static_cast<int>(k.cy) - 60; v <= static_cast<int>(k.cy) + 60; ++v) {
    int n = 0;  // no-return pixels among the leftmost 60 columns (jitter moves the band's border)
    for (int u = 0; u < 60; ++u) n += std::isfinite(r.sensed.depth_m.at<float>(v, u)) ? 0 : 1;
    widths.push_back(n);
  }
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  const double measured = widths[widths.size() / 2];
  const double expected = k.fx * p.baseline_m / z;
  rows.push_back(row("stereo: left-edge invalid band, wall 1.5 m", "px", expected, measured, "±1.5 px",
                     std::abs(measured - expected) <= 1.5));
}

void lever_head_on(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  const auto k = CameraIntrinsics::xtion();
  for (const char* material : {"chrome", "matte"}) {
    const scenes::SceneBuild build = scenes::build_scene(scenes::parse_scene_spec(
        fmt::format("family: calibration\ndoor: {{width: 0.9}}\nfixtures: [{{kind: lever, material: {}, height: 1.0}}]\n",
                    material),
        "calibration lever"));
    const Eigen::Vector3d p_WG = build.truth.handles.at(0).p_WG;
    const Rendered r = render(build, camera_looking(p_WG + Eigen::Vector3d(1.0, 0, 0), {-1, 0, 0}), p, seed);
    int bar = 0, returned = 0;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const int ti = r.scene->truth_index(r.ideal.geom_id.at<int>(v, u));
        if (ti < 0 || build.truth.geoms[ti].name.find("_bar") == std::string::npos) continue;
        ++bar;
        // A return from the bar itself, not depth that lateral jitter carried in from the door.
        const float zs = r.sensed.depth_m.at<float>(v, u), zi = r.ideal.depth_m.at<float>(v, u);
        returned += (std::isfinite(zs) && std::abs(zs - zi) < 0.02f) ? 1 : 0;
      }
    }
    const double pct = bar ? 100.0 * returned / bar : 0.0;
    if (std::string(material) == "chrome") {
      rows.push_back(row("chrome lever bar head-on at 1 m: returns", "%", 0.0, pct, "< 15%", pct < 15.0));
      rows.push_back(row("chrome lever bar head-on at 1 m: highlight pixels", "px", 1.0, returned, ">= 1", returned >= 1));
    } else {
      rows.push_back(row("matte lever bar head-on at 1 m: returns", "%", 100.0, pct, "> 80%", pct > 80.0));
    }
  }
}

void incidence(const SensorProfile& p, std::uint64_t seed, std::vector<CheckRow>& rows) {
  const auto k = CameraIntrinsics::xtion();
  for (double deg : {30.0, 85.0}) {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector3d forward(-std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d hit(0.0, 0.0, 1.5);
    const Rendered r = render(wall_scene(), camera_looking(hit - 2.0 * forward, forward), p, seed);
    int n = 0, returned = 0;
    for (int v = static_cast<int>(k.cy) - 10; v <= static_cast<int>(k.cy) + 10; ++v) {
      for (int u = static_cast<int>(k.cx) - 10; u <= static_cast<int>(k.cx) + 10; ++u) {
        ++n;
        returned += std::isfinite(r.sensed.depth_m.at<float>(v, u)) ? 1 : 0;
      }
    }
    const double pct = 100.0 * returned / n;
    if (deg < 60) {
      rows.push_back(row("wall at 30 deg incidence: returns", "%", 100.0, pct, "> 95%", pct > 95.0));
    } else {
      rows.push_back(row("wall at 85 deg incidence: returns", "%", 0.0, pct, "< 1%", pct < 1.0));
    }
  }
}

}  // namespace

std::vector<CheckRow> run_sensor_check(const SensorProfile& profile, std::uint64_t seed) {
  std::vector<CheckRow> rows;
  wall_noise(profile, seed, rows);
  wall_autocorrelation(profile, seed, rows);
  box_shadow(profile, seed, rows);
  stereo_edge_band(profile, seed, rows);
  lever_head_on(profile, seed, rows);
  incidence(profile, seed, rows);
  return rows;
}

}  // namespace doorsim::sim
