// Generated scenes render: a sample of 50 drawn from several seed ranges, chosen to cover every
// handle kind and finish the generator draws, each compiled, rendered with the head on its
// handle (or its door), and its handle seen in the label image where it has one.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/generator.h"
#include "doorsim/scenes/scene_builder.h"
#include "doorsim/sim/frame_source.h"

namespace doorsim::sim {
namespace {

TEST(GeneratedScenes, ASampleOfFiftyCoveringEveryKindAndFinishRenders) {
  const scenes::GeneratorConfig config = scenes::resolve_generator_config("default");
  std::set<std::string> wanted_kinds, wanted_finishes{"matte", "painted", "brushed", "chrome", "dark"};
  // Door leaves too: glass and dark ones are drawn rarely, and must render (labels, ideal depth).
  const std::set<std::string> wanted_leaves{"painted", "matte", "brushed", "glass", "dark"};
  for (const auto& k : scenes::fixture_kinds())
    if (static_cast<int>(k.cls) >= 10 && static_cast<int>(k.cls) < 20) wanted_kinds.insert(k.name);
  // Greedy: from several seed ranges in turn, keep a scene when it brings a handle kind or finish
  // not yet in the sample, then fill up to 50 with the next seeds (walls and handle-less doors).
  std::vector<scenes::GeneratedScene> sample;
  std::set<std::string> kinds, finishes, leaves;
  int walls = 0;
  for (std::uint64_t i = 0; sample.size() < 50 && i < 4000; ++i) {
    const std::uint64_t seed = std::vector<std::uint64_t>{7, 40000, 77000, 12345}[i % 4] + i / 4;
    scenes::GeneratedScene g = scenes::generate_scene(config, seed);
    bool brings = kinds.size() == wanted_kinds.size() && finishes.size() == wanted_finishes.size() &&
                  leaves.size() == wanted_leaves.size();
    if (g.spec.door.present) {
      brings = brings || !leaves.count(scenes::to_string(g.spec.door.material));
      leaves.insert(scenes::to_string(g.spec.door.material));
    }
    for (const auto& f : g.spec.fixtures) {
      const int cls = static_cast<int>(scenes::find_fixture_kind(f.kind)->cls);
      if (cls < 10 || cls >= 20) continue;
      brings = brings || !kinds.count(f.kind) || !finishes.count(scenes::to_string(f.material));
      kinds.insert(f.kind);
      finishes.insert(scenes::to_string(f.material));
    }
    walls += !g.spec.door.present;
    if (brings) sample.push_back(std::move(g));
  }
  EXPECT_EQ(kinds, wanted_kinds);
  EXPECT_EQ(finishes, wanted_finishes);
  EXPECT_EQ(leaves, wanted_leaves);
  ASSERT_EQ(sample.size(), 50u);

  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  int handles_seen = 0, handles = 0;
  for (const auto& g : sample) {
    const scenes::SceneBuild build = scenes::build_scene(g.spec);
    auto model = SceneModel::compile(build, robot_model::CameraIntrinsics::xtion());
    FrameSource source(model, robot);  // ideal sensor: what the scene is, not what a sensor sees
    ViewRequest req;
    req.X_WB = robot_model::base_pose({1.0, 0.0, 0.0});
    req.aim = HeadAim::kLookAtHandle;
    const Frame f = source.render(req);
    int with_depth = 0;
    std::set<int> classes;
    for (int r = 0; r < f.depth_m.rows; r += 4)
      for (int c = 0; c < f.depth_m.cols; c += 4) {
        with_depth += std::isfinite(f.depth_m.at<float>(r, c));
        classes.insert(f.labels.at<unsigned char>(r, c));
      }
    EXPECT_GT(with_depth, 19200 * 9 / 10) << g.spec.name << ": the wall fills the view";
    EXPECT_TRUE(classes.count(static_cast<int>(g.spec.door.present ? scenes::SemanticClass::kDoor
                                                                   : scenes::SemanticClass::kWall)))
        << g.spec.name;
    for (const auto& h : build.truth.handles) {
      ++handles;
      const Eigen::Vector3d p_C = f.X_WC.inverse() * h.p_WG;
      const auto uv = f.intrinsics.project(p_C);
      if (!uv) continue;
      bool seen = false;
      for (int dv = -6; dv <= 6 && !seen; ++dv)
        for (int du = -6; du <= 6 && !seen; ++du) {
          const int u = static_cast<int>(std::lround(uv->x())) + du, v = static_cast<int>(std::lround(uv->y())) + dv;
          if (u < 0 || v < 0 || u >= f.labels.cols || v >= f.labels.rows) continue;
          const int cls = f.labels.at<unsigned char>(v, u);
          seen = cls >= 10 && cls < 20;
        }
      handles_seen += seen;
      EXPECT_TRUE(seen) << g.spec.name << ": " << h.kind << " not in its own view";
    }
  }
  EXPECT_GT(handles, 20);
  EXPECT_EQ(handles_seen, handles);
}

}  // namespace
}  // namespace doorsim::sim
