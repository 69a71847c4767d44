// Detector benchmarks (issue: handle detector). Run:
//   build/tests/bench/detector_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "doorsim/perception/handle_detector.h"
#include "doorsim/perception/stages.h"
#include "typical_frame.h"

namespace {

using namespace doorsim;


void BM_DetectFull(benchmark::State& state) {
  const sim::Frame& f = bench::typical_frame();
  const perception::HandleDetector detector;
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
BENCHMARK(BM_DetectFull)->Unit(benchmark::kMillisecond)->UseRealTime();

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

}  // namespace

BENCHMARK_MAIN();
