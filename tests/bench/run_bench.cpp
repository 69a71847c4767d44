// Throughput of `doorsim run`: render + sensor model + detector + ensemble + scoring per view, on
// both cores (two worker threads), with the default ensemble. Target: >= 25 views/s. Run:
//   build/tests/bench/run_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <filesystem>
#include <fstream>

#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/scenarios/suite_runner.h"

namespace {

using namespace doorsim;
namespace fs = std::filesystem;

// 48 views: a lever door, a knob door and a distractor wall from 16 approaches each.
const char* kSuite = R"(
suite: bench
seed: 1
defaults:
  approach: {sweep: {distance_m: [0.8, 1.4, 4], yaw_deg: [-30, 30, 4]}}
scenarios:
  - scenes: [oak_lever_matte, office_knob_chrome, wall_switches_sign]
)";

// Runs the suite's every view (no resuming, no triage) once per iteration on state.range(0) threads.
void run_views(benchmark::State& state, const char* suite_text, const char* name) {
  const auto file = ensemble::default_ensemble_path();
  if (!fs::exists(file)) {
    state.SkipWithError("no default ensemble: run `doorsim ensemble` first");
    return;
  }
  const ensemble::StackedEnsemble e = ensemble::StackedEnsemble::load(file);
  const fs::path dir = fs::temp_directory_path() / name;
  fs::create_directories(dir);
  std::ofstream(dir / "bench.yaml") << suite_text;
  const scenarios::SuiteSpec suite = scenarios::load_suite(dir / "bench.yaml");
  scenarios::RunOptions o;
  o.jobs = static_cast<int>(state.range(0));
  o.triage = false;
  o.model = "default";
  std::size_t views = 0;
  for (auto _ : state) {
    fs::remove_all(dir / "out");  // no resuming: every view runs
    views += scenarios::run_suite(suite, e, o, dir / "out").views.size();
  }
  state.counters["views_per_s"] = benchmark::Counter(static_cast<double>(views), benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}

void BM_RunViews(benchmark::State& state) { run_views(state, kSuite, "doorsim_run_bench"); }
BENCHMARK(BM_RunViews)->Arg(2)->Arg(1)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The exam's shape: generated scenes (free seed range, not the exam's) with 20 views each over the
// envelope, the head from the door prior: a new scene model and rendering context every 20 views.
const char* kGeneratedSuite = R"(
suite: bench_generated
seed: 1
defaults:
  approach: {random: {count: 20, distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}}
scenarios:
  - generated: {config: default, seeds: [1000, 1005]}
)";

void BM_RunGeneratedViews(benchmark::State& state) { run_views(state, kGeneratedSuite, "doorsim_run_bench_generated"); }
BENCHMARK(BM_RunGeneratedViews)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  // As the doorsim command does (tools/src/main.cpp): frame buffers stay in the heap.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
