// Detector benchmarks (issue: handle detector; the depth-PNG path: issue 19). Run:
//   build/tests/bench/detector_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "doorsim/perception/cloud_io.h"
#include "doorsim/perception/depth_image_io.h"
#include "doorsim/perception/handle_detector.h"
#include "doorsim/perception/stages.h"
#include "doorsim/sim/frame_io.h"
#include "typical_frame.h"

namespace {

using namespace doorsim;


// Arg 1: with the height image too, as for a model whose members read it (7_images_ms is its cost).
void BM_DetectFull(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  perception::DetectorParams params;
  params.height_image = state.range(0) != 0;
  const perception::HandleDetector detector(params);
  perception::StageTimes sum;
  for (auto _ : state) {
    const perception::Detection d = detector.detect(*f.cloud_C, f.X_BC, f.intrinsics);
    benchmark::DoNotOptimize(d.candidates.data());
    sum.transform_filter += d.times.transform_filter;
    sum.voxel += d.times.voxel;
    sum.plane += d.times.plane;
    sum.solid += d.times.solid;
    sum.specular += d.times.specular;
    sum.side += d.times.side;
    sum.images += d.times.images;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["1_filter_ms"] = sum.transform_filter / n;
  state.counters["2_voxel_ms"] = sum.voxel / n;
  state.counters["3_planes_ms"] = sum.plane / n;
  state.counters["4_solid_ms"] = sum.solid / n;
  state.counters["5_specular_ms"] = sum.specular / n;
  state.counters["6_side_ms"] = sum.side / n;
  state.counters["7_images_ms"] = sum.images / n;
}
BENCHMARK(BM_DetectFull)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HeightBand(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  for (auto _ : state) {
    auto band = perception::height_band(*f.cloud_C, f.X_BC, 0.7, 1.1);
    benchmark::DoNotOptimize(band.points_B.get());
  }
}
BENCHMARK(BM_HeightBand)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VoxelGrid(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  const auto band = perception::height_band(*f.cloud_C, f.X_BC, 0.7, 1.1);
  for (auto _ : state) {
    auto v = perception::voxel_downsample(*band.points_B, 0.01);
    benchmark::DoNotOptimize(v.get());
  }
}
BENCHMARK(BM_VoxelGrid)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DoorPlanes(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  const auto band = perception::height_band(*f.cloud_C, f.X_BC, 0.7, 1.1);
  const auto voxels = perception::voxel_downsample(*band.points_B, 0.01);
  const perception::DetectorParams p;
  for (auto _ : state) {
    std::vector<std::vector<int>> inliers;
    auto planes = perception::find_door_planes(*voxels, f.X_BC.translation(), p, inliers);
    benchmark::DoNotOptimize(planes.data());
  }
}
BENCHMARK(BM_DoorPlanes)->Unit(benchmark::kMillisecond)->UseRealTime();

// The reflective-patch stage alone (shadow_fill_width_m 0.10), given the view's regions without
// returns as the detector shares them with the specular stage: what it adds to a view.
void BM_ReflectivePatches(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  perception::DetectorParams p;
  p.shadow_fill_width_m = 0.10;
  const perception::Detection d = perception::HandleDetector(p).detect(*f.cloud_C, f.X_BC, f.intrinsics);
  const perception::ImageView view{f.cloud_C.get(), f.intrinsics, f.X_BC};
  const perception::NoReturns regions = perception::no_returns(view, p);
  cv::Mat labels;
  perception::find_specular_handles(view, d.planes, p, labels, &regions);
  for (auto _ : state) {
    const cv::Mat patches = perception::reflective_patches(view, labels, p, &regions);
    benchmark::DoNotOptimize(patches.data);
  }
}
BENCHMARK(BM_ReflectivePatches)->Unit(benchmark::kMillisecond)->UseRealTime();

// The view's pixels without returns and their labelling, once per view (state.range(0): the
// speckle opening's square, 0 = off).
void BM_NoReturns(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  perception::DetectorParams p;
  p.speckle_open_px = static_cast<int>(state.range(0));
  const perception::ImageView view{f.cloud_C.get(), f.intrinsics, f.X_BC};
  for (auto _ : state) {
    const perception::NoReturns r = perception::no_returns(view, p);
    benchmark::DoNotOptimize(r.labels.data);
  }
}
BENCHMARK(BM_NoReturns)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The typical frame as a recording would hold it: a 640×480 16-bit depth PNG in millimetres.
const std::filesystem::path& typical_depth_png() {
  static const std::filesystem::path file = [] {
    const auto path = std::filesystem::temp_directory_path() / "doorsim_detector_bench_depth.png";
    cv::imwrite(path.string(), sim::depth_to_mm16(bench::typical_frame().depth_m));
    return path;
  }();
  return file;
}

// `detect --depth FILE.png --intrinsics K --joints ...` end to end but for writing the outputs:
// the PNG read and decoded, back-projected into the organized cloud, and the whole detector.
void BM_DetectDepthPng(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  const auto& png = typical_depth_png();
  const perception::HandleDetector detector;
  double read_ms = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const perception::LoadedCloud loaded = perception::load_depth_image(png, f.intrinsics);
    read_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const perception::Detection d = detector.detect(*loaded.cloud_C, f.X_BC, f.intrinsics);
    benchmark::DoNotOptimize(d.candidates.data());
  }
  state.counters["0_read_ms"] = read_ms / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DetectDepthPng)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with the camera pose from the floor (`--auto-level`) instead of the joints. The typical
// frame, aimed at the handle from 1.1 m, shows too little floor for it (the door fills the view),
// so this one stands 1.5 m back with the head tilted 15° down: the floor fills the lower image.
const std::filesystem::path& floor_depth_png() {
  static const std::filesystem::path file = [] {
    auto scene = sim::SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene("hotel_lever_chrome")),
                                          robot_model::CameraIntrinsics::xtion());
    auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
    sim::FrameSource source(scene, robot, sim::load_sensor_profile("xtion"));
    sim::ViewRequest view;
    view.X_WB = robot_model::base_pose({1.5, 0.0, 0.0});
    view.aim = sim::HeadAim::kJoints;
    view.joints.head_2 = 15.0 * M_PI / 180.0;
    view.sensor_seed = 7;
    const auto path = std::filesystem::temp_directory_path() / "doorsim_detector_bench_floor_depth.png";
    cv::imwrite(path.string(), sim::depth_to_mm16(source.render(view).depth_m));
    return path;
  }();
  return file;
}

void BM_DetectDepthPngAutoLevel(benchmark::State& state) {
  const auto k = robot_model::CameraIntrinsics::xtion();
  const auto& png = floor_depth_png();
  const perception::HandleDetector detector;
  try {
    perception::auto_level(*perception::load_depth_image(png, k).cloud_C, png.string());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  double level_ms = 0;
  for (auto _ : state) {
    const perception::LoadedCloud loaded = perception::load_depth_image(png, k);
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::Isometry3d X_BC = perception::auto_level(*loaded.cloud_C, png.string());
    level_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const perception::Detection d = detector.detect(*loaded.cloud_C, X_BC, k);
    benchmark::DoNotOptimize(d.candidates.data());
  }
  state.counters["0_auto_level_ms"] = level_ms / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DetectDepthPngAutoLevel)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
