// Long-run memory: peak and current resident set size over a 2,000-view `doorsim run` (the run
// loop itself: render, sensor, detector, ensemble, scoring, view records), read after 500, 1,000,
// 1,500 and 2,000 views, and the slope in bytes per view between the first and the last reading.
// It must not grow with the number of views beyond the view results the report is built from
// (a few hundred bytes each). Run:
//   build/tests/bench/memory_bench
// DOORSIM_MEMORY_BENCH_VIEWS sets the number of views (the ctest smoke run uses 64); the default
// ensemble is used when it exists, else a small synthetic one.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/scenarios/suite_runner.h"
#include "synthetic_ensemble.h"

namespace {

using namespace doorsim;
namespace fs = std::filesystem;

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

double current_rss_bytes() {
  std::ifstream in("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  in >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// Bytes malloc has handed out and not had back, over every arena (mmapped blocks included): what
// the program holds, as opposed to what the allocator keeps for it.
double heap_in_use_bytes() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd);
}

int views_wanted() {
  const char* env = std::getenv("DOORSIM_MEMORY_BENCH_VIEWS");
  const int n = env ? std::atoi(env) : 2000;
  return n >= 8 ? n : 2000;
}

void BM_RunMemory(benchmark::State& state) {
  const int total = views_wanted();
  const fs::path file = ensemble::default_ensemble_path();
  const bool have_default = fs::exists(file);
  const ensemble::StackedEnsemble e = have_default ? ensemble::StackedEnsemble::load(file) : testing::synthetic_ensemble();
  // One folder per process: the ctest smoke run may run beside a long one.
  const fs::path dir = fs::temp_directory_path() / ("doorsim_memory_bench_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Four catalogue scenes (a lever, a chrome knob, a pull bar, a distractor wall), a quarter of
  // the views each, random approaches over the envelope: a new rendering context every 32 views.
  std::ofstream(dir / "memory.yaml") << "suite: memory\nseed: 3\ndefaults:\n  approach: {random: {count: " << total / 4
                                     << ", distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}}\n"
                                        "scenarios:\n  - scenes: [oak_lever_matte, office_knob_chrome, "
                                        "steel_pull_bar_brushed, wall_switches_sign]\n";
  const scenarios::SuiteSpec suite = scenarios::load_suite(dir / "memory.yaml");
  scenarios::RunOptions o;
  o.jobs = 2;
  o.triage = false;  // triage folders are files on disk, not memory; 5 MB each
  o.model = have_default ? "default" : "synthetic";
  const int n = total / 4 * 4;
  const std::vector<int> marks{n / 4, n / 2, 3 * n / 4, n};
  std::vector<double> peak(marks.size(), 0.0), current(marks.size(), 0.0), in_use(marks.size(), 0.0);
  std::mutex m;
  double result_bytes = 0;
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    const auto out = scenarios::run_suite(suite, e, o, dir / "out", [&](int done, int) {
      std::lock_guard<std::mutex> lock(m);
      for (std::size_t k = 0; k < marks.size(); ++k)
        if (done == marks[k]) peak[k] = peak_rss_bytes(), current[k] = current_rss_bytes(), in_use[k] = heap_in_use_bytes();
    });
    // What the run keeps per view by design (the results the report is built from), as JSON text:
    // a bound on the growth to expect.
    for (const auto& v : out.views) result_bytes += static_cast<double>(v.to_json().dump().size());
  }
  for (std::size_t k = 0; k < marks.size(); ++k) {
    state.counters["peak_MB_at_" + std::to_string(marks[k])] = peak[k] / 1e6;
    state.counters["rss_MB_at_" + std::to_string(marks[k])] = current[k] / 1e6;
    state.counters["heap_MB_at_" + std::to_string(marks[k])] = in_use[k] / 1e6;
  }
  const double span = marks.back() - marks.front();
  state.counters["peak_slope_B_per_view"] = (peak.back() - peak.front()) / span;
  state.counters["rss_slope_B_per_view"] = (current.back() - current.front()) / span;
  // The second half alone (after the allocator's pools have filled).
  state.counters["peak_slope_2nd_half_B_per_view"] = (peak.back() - peak[1]) / (marks.back() - marks[1]);
  state.counters["rss_slope_2nd_half_B_per_view"] = (current.back() - current[1]) / (marks.back() - marks[1]);
  state.counters["result_json_B_per_view"] = result_bytes / n;
  state.counters["heap_slope_B_per_view"] = (in_use.back() - in_use.front()) / span;
  state.counters["views"] = n;
  state.SetLabel(have_default ? "default ensemble" : "synthetic ensemble");
  fs::remove_all(dir);
}
BENCHMARK(BM_RunMemory)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  // As `doorsim` itself (tools/src/main.cpp): frame buffers stay in the heap instead of going back
  // to the kernel after every view.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
