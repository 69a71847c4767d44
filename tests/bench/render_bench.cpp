// Rendering benchmarks (issue: foundation). Run:
//   build/tests/bench/render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Figures go to docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include "doorsim/robot_model/base_pose.h"
#include "doorsim/robot_model/look_at.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_source.h"
#include "doorsim/sim/renderer.h"
#include "doorsim/sim/sensor_profile.h"

namespace {

using namespace doorsim;

const char* kScene = "hotel_lever_chrome";  // door, frame, handle and three distractors: a typical scene

std::shared_ptr<const sim::SceneModel> compile() {
  return sim::SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene(kScene)),
                                  robot_model::CameraIntrinsics::xtion());
}

Eigen::Isometry3d typical_view(const sim::SceneModel& scene) {
  const auto robot = robot_model::ReemModel::load_default();
  const Eigen::Isometry3d X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
  const auto aim = robot_model::look_at(robot, X_WB, scene.truth().handles.at(0).p_WG);
  return robot.X_WC(X_WB, aim.joints);
}

// Scene load: spec → MJCF → mjModel, plus one renderer's GL context and MuJoCo render context.
void BM_SceneLoad(benchmark::State& state) {
  for (auto _ : state) {
    auto scene = compile();
    sim::Renderer renderer(scene);
    benchmark::DoNotOptimize(renderer.scene().model());
  }
}
BENCHMARK(BM_SceneLoad)->Unit(benchmark::kMillisecond)->UseRealTime();

// The scene alone: spec → MJCF → mjModel, no rendering context.
void BM_SceneCompile(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(compile()->model());
}
BENCHMARK(BM_SceneCompile)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderDepthLabels(benchmark::State& state) {
  auto scene = compile();
  sim::Renderer renderer(scene);
  const auto X_WC = typical_view(*scene);
  for (auto _ : state) {
    auto images = renderer.render(X_WC, false);
    benchmark::DoNotOptimize(images.depth_m.data);
  }
}
BENCHMARK(BM_RenderDepthLabels)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderDepthLabelsRgb(benchmark::State& state) {
  auto scene = compile();
  sim::Renderer renderer(scene);
  const auto X_WC = typical_view(*scene);
  for (auto _ : state) {
    auto images = renderer.render(X_WC, true);
    benchmark::DoNotOptimize(images.bgr.data);
  }
}
BENCHMARK(BM_RenderDepthLabelsRgb)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole Frame: look-at, render, label mapping and the organized cloud.
void BM_FrameDepthLabels(benchmark::State& state) {
  auto scene = compile();
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  sim::FrameSource source(scene, robot);
  sim::ViewRequest view;
  view.X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
  view.aim = sim::HeadAim::kLookAtHandle;
  for (auto _ : state) {
    auto frame = source.render(view);
    benchmark::DoNotOptimize(frame.cloud_C.get());
  }
}
BENCHMARK(BM_FrameDepthLabels)->Unit(benchmark::kMillisecond)->UseRealTime();

// The robot 1.1 m from the door, 0.3 rad off facing it, the head on the handle.
sim::ViewRequest typical_request() {
  sim::ViewRequest view;
  view.X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
  view.aim = sim::HeadAim::kLookAtHandle;
  return view;
}

// A new scene's first sensor frame (xtion profile): what every scenario of a suite pays once per
// block of views — compile, a GL and MuJoCo context, and the first renders, which compile
// llvmpipe's shaders for that context — against the same frame once warm.
void BM_NewSceneFirstSensorFrame(benchmark::State& state) {
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  const sim::SensorProfile xtion = sim::load_sensor_profile("xtion");
  for (auto _ : state) {
    sim::FrameSource source(compile(), robot, xtion);
    auto frame = source.render(typical_request());
    benchmark::DoNotOptimize(frame.cloud_C.get());
  }
}
BENCHMARK(BM_NewSceneFirstSensorFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WarmSensorFrame(benchmark::State& state) {
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  sim::FrameSource source(compile(), robot, sim::load_sensor_profile("xtion"));
  for (auto _ : state) {
    auto frame = source.render(typical_request());
    benchmark::DoNotOptimize(frame.cloud_C.get());
  }
}
BENCHMARK(BM_WarmSensorFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
