// Sensor model benchmarks (issue: structured-light sensor model). Run:
//   build/tests/bench/sensor_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "doorsim/robot_model/base_pose.h"
#include "doorsim/robot_model/look_at.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_source.h"
#include "doorsim/sim/sensor_model.h"

namespace {

using namespace doorsim;

struct Setup {
  std::shared_ptr<const sim::SceneModel> scene;
  Eigen::Isometry3d X_WC;
  Setup() {
    scene = sim::SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene("hotel_lever_chrome")),
                                     robot_model::CameraIntrinsics::xtion());
    const auto robot = robot_model::ReemModel::load_default();
    const Eigen::Isometry3d X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
    X_WC = robot.X_WC(X_WB, robot_model::look_at(robot, X_WB, scene->truth().handles.at(0).p_WG).joints);
  }
};

// The whole sensor model on one frame, projector render included (the plain render excluded).
void BM_SensorModelXtion(benchmark::State& state) {
  Setup s;
  sim::Renderer renderer(s.scene);
  const sim::RenderImages ideal = renderer.render(s.X_WC, false);
  sim::SensorModel model(sim::load_sensor_profile("xtion"));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto out = model.apply(ideal, s.X_WC, renderer, ++seed);
    benchmark::DoNotOptimize(out.depth_m.data);
  }
}
BENCHMARK(BM_SensorModelXtion)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with white axial noise (correlated_noise off): the correlated field's cost is the
// difference, measured back to back in one process.
void BM_SensorModelXtionWhiteNoise(benchmark::State& state) {
  Setup s;
  sim::Renderer renderer(s.scene);
  const sim::RenderImages ideal = renderer.render(s.X_WC, false);
  sim::SensorProfile profile = sim::load_sensor_profile("xtion");
  profile.correlated_noise = false;
  sim::SensorModel model(profile);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto out = model.apply(ideal, s.X_WC, renderer, ++seed);
    benchmark::DoNotOptimize(out.depth_m.data);
  }
}
BENCHMARK(BM_SensorModelXtionWhiteNoise)->Unit(benchmark::kMillisecond)->UseRealTime();

// Its parts: the projector's depth render, and the per-pixel incidence angles.
void BM_ProjectorRender(benchmark::State& state) {
  Setup s;
  sim::Renderer renderer(s.scene);
  cv::Mat depth;
  for (auto _ : state) {
    renderer.render_depth(s.X_WC, sim::Renderer::kProjectorMarginPx, depth);
    benchmark::DoNotOptimize(depth.data);
  }
}
BENCHMARK(BM_ProjectorRender)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IncidenceCosines(benchmark::State& state) {
  Setup s;
  sim::Renderer renderer(s.scene);
  const sim::RenderImages ideal = renderer.render(s.X_WC, false);
  cv::Mat cos_theta;
  for (auto _ : state) {
    sim::incidence_cosines(ideal.depth_m, ideal.geom_id, *s.scene, s.X_WC, cos_theta);
    benchmark::DoNotOptimize(cos_theta.data);
  }
}
BENCHMARK(BM_IncidenceCosines)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole sensor Frame: render + sensor model + labels + cloud.
void BM_FrameXtion(benchmark::State& state) {
  Setup s;
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  sim::FrameSource source(s.scene, robot, sim::load_sensor_profile("xtion"));
  sim::ViewRequest view;
  view.X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
  view.aim = sim::HeadAim::kLookAtHandle;
  for (auto _ : state) {
    ++view.sensor_seed;
    auto frame = source.render(view);
    benchmark::DoNotOptimize(frame.cloud_C.get());
  }
}
BENCHMARK(BM_FrameXtion)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
