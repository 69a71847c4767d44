// The detector on rendered catalog scenes through the xtion sensor model, over the approach
// envelope of the detector issue: distance 0.7–1.5 m, lateral ±0.3 m, yaw ±40°, head aimed at
// the handle. Asserts recall, grasp-point error and side accuracy; prints the full report,
// including the candidates distractors and plain walls produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

#include "doorsim/perception/handle_detector.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenarios/truth_match.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_source.h"
#include "pcl_cloud.h"

namespace doorsim {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)];
}

struct Tally {
  int views = 0, found = 0;
};

TEST(DetectorAccuracy, RecallGraspErrorAndSideOverTheEnvelope) {
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  const sim::SensorProfile xtion = sim::load_sensor_profile("xtion");
  const perception::HandleDetector detector;
  std::mt19937 rng(20261213);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); };

  std::map<std::string, Tally> by_material;
  std::vector<double> errors;
  int side_ok = 0, side_total = 0, views = 0;
  std::map<std::string, int> other_candidates;  // what non-handle candidates hit
  std::vector<std::string> misses, side_misses;
  const int views_per_scene = 8;
  for (const std::string& name : scenes::catalog_names()) {
    const scenes::SceneBuild build = scenes::build_scene(scenes::load_catalog_scene(name));
    auto scene = sim::SceneModel::compile(build, robot_model::CameraIntrinsics::xtion());
    sim::FrameSource source(scene, robot, xtion);
    const int n = build.truth.handles.empty() ? 2 : views_per_scene;
    for (int i = 0; i < n; ++i) {
      sim::ViewRequest view;
      view.X_WB = robot_model::base_pose({uniform(0.7, 1.5), uniform(-0.3, 0.3), uniform(-40, 40) * M_PI / 180});
      view.aim = sim::HeadAim::kLookAtHandle;
      view.sensor_seed = rng();
      const sim::Frame f = source.render(view);
      const perception::Detection det = detector.detect(*f.cloud_C, f.X_BC, f.intrinsics);
      const scenarios::TruthMatch match = scenarios::match_to_truth(det, f);
      for (std::size_t h = 0; h < f.truth->handles.size(); ++h) {
        const auto& truth = f.truth->handles[h];
        ++views;
        Tally& t = by_material[scenes::to_string(truth.material)];
        ++t.views;
        const scenarios::HandleMatch& hm = match.handles[h];
        if (hm.candidate < 0) {
          misses.push_back(name + " seed " + std::to_string(view.sensor_seed));
          continue;
        }
        ++t.found;
        errors.push_back(hm.error_m);
        ++side_total;
        if (hm.side_correct) {
          ++side_ok;
        } else {
          side_misses.push_back(name + ": truth " + scenes::to_string(truth.side) + ", said " +
                                perception::to_string(det.candidates[hm.candidate].side));
        }
      }
      // What the candidates that are not handles hit.
      for (const auto& m : match.candidates) {
        if (m.handle < 0) other_candidates[m.hit]++;
      }
    }
  }
  int matte_views = 0, matte_found = 0;
  std::printf("\nDetector accuracy over %d handle views (xtion sensor):\n", views);
  for (const auto& [material, t] : by_material) {
    std::printf("  %-8s recall %5.1f%% (%d/%d)\n", material.c_str(), 100.0 * t.found / t.views, t.found, t.views);
    if (material != "chrome") {
      matte_views += t.views;
      matte_found += t.found;
    }
  }
  const double median = quantile(errors, 0.5), p95 = quantile(errors, 0.95);
  std::printf("  grasp error: median %.1f mm, 95th percentile %.1f mm\n", median * 1e3, p95 * 1e3);
  std::printf("  side correct: %.1f%% (%d/%d)\n", 100.0 * side_ok / std::max(1, side_total), side_ok, side_total);
  std::printf("  candidates that are not handles, by what they hit:");
  for (const auto& [hit, count] : other_candidates) std::printf(" %s %d,", hit.c_str(), count);
  std::printf("\n");
  for (std::size_t i = 0; i < std::min<std::size_t>(misses.size(), 10); ++i) std::printf("  missed: %s\n", misses[i].c_str());
  for (std::size_t i = 0; i < std::min<std::size_t>(side_misses.size(), 30); ++i) std::printf("  side: %s\n", side_misses[i].c_str());

  EXPECT_GE(views, 200);
  ASSERT_GT(matte_views, 0);
  EXPECT_GE(static_cast<double>(matte_found) / matte_views, 0.98);
  ASSERT_GT(by_material["chrome"].views, 0);
  EXPECT_GE(static_cast<double>(by_material["chrome"].found) / by_material["chrome"].views, 0.95);
  EXPECT_LE(median, 0.02);
  EXPECT_LE(p95, 0.03);  // 34.6 mm before holes' grasp points were corrected for parallax, 22.2 after
  EXPECT_GE(static_cast<double>(side_ok) / side_total, 0.95);
}

}  // namespace
}  // namespace doorsim
