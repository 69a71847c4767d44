// The scene generator's cost: drawing, writing out, parsing back and building scenes from the
// default config (every fit check included). Target: 1,000 scenes in under 10 s. Run:
//   build/tests/bench/generator_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "doorsim/scenes/generator.h"

namespace {

using namespace doorsim;

void BM_GenerateScenes(benchmark::State& state) {
  const scenes::GeneratorConfig config = scenes::resolve_generator_config("default");
  const auto count = static_cast<std::uint64_t>(state.range(0));
  std::uint64_t first = 0, redraws = 0;
  for (auto _ : state) {
    for (std::uint64_t s = 0; s < count; ++s) redraws += static_cast<std::uint64_t>(scenes::generate_scene(config, first + s).redraws);
    first += count;
  }
  state.counters["scenes_per_s"] = benchmark::Counter(static_cast<double>(first), benchmark::Counter::kIsRate);
  state.counters["redraws_per_scene"] = static_cast<double>(redraws) / static_cast<double>(first);
}
BENCHMARK(BM_GenerateScenes)->Arg(1000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The same written to a folder (gen_NNNNNNN.yaml per scene and index.csv), as `scenes generate` does.
void BM_WriteGeneratedScenes(benchmark::State& state) {
  const scenes::GeneratorConfig config = scenes::resolve_generator_config("default");
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_generator_bench";
  for (auto _ : state) scenes::write_generated_scenes(config, 0, static_cast<int>(state.range(0)), dir);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriteGeneratedScenes)->Arg(1000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
