// doorsim sensor-compare: a flat patch of a real sensor's cloud against the same plane rendered
// through a sensor profile, measured the same way (sim/plane_patch.h), side by side.
#include <fmt/format.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli_values.h"
#include "commands.h"
#include "doorsim/core/input_error.h"
#include "doorsim/perception/cloud_io.h"
#include "doorsim/perception/depth_image_io.h"
#include "doorsim/sim/sensor_compare.h"

namespace doorsim::tools {
namespace {

struct CompareArgs {
  std::string real, box, sensor = "xtion", intrinsics;
  double depth_scale = 0.001;
  std::uint64_t seed = 1;
};

std::string value(double x, const char* spec) { return std::isfinite(x) ? fmt::format(fmt::runtime(spec), x) : "-"; }

int run_compare(const CompareArgs& a) {
  const auto numbers = parse_numbers("--box", a.box, 4);
  for (double x : numbers) {
    if (x != std::floor(x)) throw InputError("--box", "", "'" + a.box + "'", "pixel coordinates must be integers");
  }
  const sim::PixelBox box{static_cast<int>(numbers[0]), static_cast<int>(numbers[1]), static_cast<int>(numbers[2]),
                          static_cast<int>(numbers[3])};
  const sim::SensorProfile profile = sim::load_sensor_profile(a.sensor);
  // A PCD, or a depth PNG with its intrinsics (a D435's recording, as `detect --depth` reads it).
  const bool png = std::filesystem::path(a.real).extension() == ".png";
  if (png && a.intrinsics.empty()) throw InputError(a.real, "--intrinsics", "", "a depth PNG needs its intrinsics");
  if (!png && !a.intrinsics.empty()) throw InputError("command line", "--intrinsics", "", "only with a depth PNG as --real");
  const perception::LoadedCloud loaded = png ? perception::load_depth_image(a.real, perception::parse_intrinsics(a.intrinsics),
                                                                            a.depth_scale, std::nullopt, a.intrinsics)
                                             : perception::load_pcd(a.real);
  if (!loaded.organized) throw InputError(a.real, "", "", "the cloud is not organized (width x height): no pixel box");
  const auto& cloud = *loaded.cloud_C;
  cv::Mat xyz(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_32FC3);
  cv::Mat depth(xyz.size(), CV_32FC1);
  for (int v = 0; v < xyz.rows; ++v)
    for (int u = 0; u < xyz.cols; ++u) {
      const auto& p = cloud(u, v);
      xyz.at<cv::Vec3f>(v, u) = cv::Vec3f(p.x, p.y, p.z);
      depth.at<float>(v, u) = std::isfinite(p.z) && p.z > 0.0f ? p.z : std::numeric_limits<float>::quiet_NaN();
    }
  const auto k = sim::intrinsics_from_points(xyz, a.real);
  const sim::SensorComparison c = sim::compare_plane_with_real(depth, k, box, profile, a.seed);

  std::cout << fmt::format("real cloud {} ({}x{}, focal length from its points {:.1f} px), box u {}-{}, v {}-{}\n",
                           a.real, k.width, k.height, k.fx, box.u0, box.u1, box.v0, box.v1);
  std::cout << fmt::format("fitted plane: distance {:.3f} m, mean depth {:.3f} m, incidence {:.1f} deg; rendered through "
                           "profile '{}', seed {}\n\n",
                           c.real.distance_m, c.real.mean_depth_m, c.real.incidence_rad * 180.0 / M_PI, profile.name,
                           a.seed);
  std::cout << fmt::format("| {:<40} | {:>9} | {:>9} |\n", "measure", "real", "sim");
  std::cout << fmt::format("|{:-<42}|{:->11}|{:->11}|\n", "", "", "");
  auto line = [](const std::string& what, const std::string& real, const std::string& sim) {
    std::cout << fmt::format("| {:<40} | {:>9} | {:>9} |\n", what, real, sim);
  };
  line("residual sigma in depth (mm)", value(c.real.sigma_m * 1e3, "{:.2f}"), value(c.sim.sigma_m * 1e3, "{:.2f}"));
  line("residual sigma along the normal (mm)", value(c.real.sigma_normal_m * 1e3, "{:.2f}"),
       value(c.sim.sigma_normal_m * 1e3, "{:.2f}"));
  for (std::size_t i = 0; i < c.real.lags_px.size(); ++i) {
    line(fmt::format("autocorrelation along a row, lag {} px", c.real.lags_px[i]), value(c.real.row_autocorr[i], "{:.2f}"),
         value(c.sim.row_autocorr[i], "{:.2f}"));
  }
  for (std::size_t i = 0; i < c.real.lags_px.size(); ++i) {
    line(fmt::format("autocorrelation along a column, lag {} px", c.real.lags_px[i]),
         value(c.real.col_autocorr[i], "{:.2f}"), value(c.sim.col_autocorr[i], "{:.2f}"));
  }
  line("smallest depth step (mm)", value(c.real.smallest_step_m * 1e3, "{:.2f}"), value(c.sim.smallest_step_m * 1e3, "{:.2f}"));
  line("pixels without return (%)", value(c.real.no_return_fraction * 100, "{:.1f}"),
       value(c.sim.no_return_fraction * 100, "{:.1f}"));
  line("fitted distance (m)", value(c.real.distance_m, "{:.3f}"), value(c.sim.distance_m, "{:.3f}"));
  line("incidence (deg)", value(c.real.incidence_rad * 180 / M_PI, "{:.1f}"), value(c.sim.incidence_rad * 180 / M_PI, "{:.1f}"));
  return 0;
}

}  // namespace

void add_sensor_compare_command(CLI::App& app, Runner& run) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sensor-compare",
      "Fit a plane in a box of a real organized cloud, render the same plane through a sensor profile, and print "
      "both side by side: residual sigma, autocorrelation along rows and columns, smallest depth step, pixels "
      "without return");
  cmd->add_option("--real", a->real, "Real organized cloud (PCD), or a 16-bit depth PNG with --intrinsics")->required();
  cmd->add_option("--intrinsics", a->intrinsics, "With a depth PNG: \"fx fy cx cy\" (px) or a camera_info YAML");
  cmd->add_option("--depth-scale", a->depth_scale, "With a depth PNG: metres per depth unit")->capture_default_str();
  cmd->add_option("--box", a->box, "Pixel box \"u0 v0 u1 v1\" (corners inclusive) on a flat surface")->required();
  cmd->add_option("--sensor", a->sensor, "Sensor profile: xtion, kinect_v1, realsense_d435, ideal, or a profile YAML")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Sensor noise seed of the rendered plane")->capture_default_str();
  cmd->callback([&run, a] { run = [a] { return run_compare(*a); }; });
}

}  // namespace doorsim::tools
