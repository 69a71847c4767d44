// One fold of every configuration of the thesis grid (3 features × 4 retained variances × 13
// classifiers), for the Type 1 problem, on one core: the work `doorsim train --grid thesis` does
// for each (configuration, type, fold) — train on nine tenths of the training split, predict the
// training and the validation part, count. The whole grid is 3 types × 10 folds of each: the
// counter grid_core_s (= seconds × 30) is a configuration's share of the grid in core-seconds,
// and their sum over the configurations, halved, is the grid's time on this machine's two cores
// (it parallelizes over configurations). Target (issue): the whole grid under 30 minutes.
//
// The data: the thesis-sized dataset (`build/tools/doorsim dataset --config
// scenarios/datasets/thesis.yaml --out out/datasets/thesis`), or the folder named by
// DOORSIM_GRID_BENCH_DATA; without it every benchmark reports an error and exits at once (as the
// ctest smoke run does). Run:
//   build/tests/bench/grid_fold_bench --benchmark_out=grid_fold.json --benchmark_out_format=json
// (about a quarter of an hour on one core; --benchmark_filter=HOG picks one feature).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/features.h"
#include "doorsim/ensemble/training_run.h"

namespace {

using namespace doorsim;
namespace fs = std::filesystem;

// The grid `train --grid thesis` runs: its features, retained variances, classifiers, types,
// folds and seed.
const ensemble::Grid& thesis_grid() {
  static const ensemble::Grid g = ensemble::load_grid("thesis");
  return g;
}

fs::path dataset_dir() {
  if (const char* env = std::getenv("DOORSIM_GRID_BENCH_DATA")) return env;
  return data_dir() / "out" / "datasets" / "thesis";
}

// Fold 0 of the grid's 10-fold split, reduced for each retained variance, per feature: built once.
struct FeatureFold {
  std::vector<ensemble::ReducedFold> by_retained;  // index as the grid's retained variances
  cv::Mat type1;                                   // labels of every training image, 0/1
  std::vector<int> groups;                         // scene variant of every training image
};

const FeatureFold* feature_fold(ensemble::FeatureKind kind, std::string* error) {
  static std::map<ensemble::FeatureKind, FeatureFold> cache;
  static std::vector<cv::Mat> images;
  static ensemble::LabelledImages train;
  if (auto it = cache.find(kind); it != cache.end()) return &it->second;
  const fs::path dir = dataset_dir();
  if (!fs::exists(dir / "manifest.csv")) {
    *error = "no dataset at " + dir.string() + ": build/tools/doorsim dataset --config scenarios/datasets/thesis.yaml --out " +
             dir.string();
    return nullptr;
  }
  if (images.empty()) {
    try {
      train = ensemble::read_split(dir, "train");
      images = ensemble::read_images(dir, train.files);
    } catch (const InputError& e) {
      *error = e.what();
      return nullptr;
    }
  }
  const cv::Mat features = ensemble::feature_matrix(images, kind);
  cv::Mat types(static_cast<int>(train.types.size()), 1, CV_32S), type1(types.size(), CV_32S);
  for (int i = 0; i < types.rows; ++i) {
    types.at<int>(i) = train.types[static_cast<std::size_t>(i)];
    type1.at<int>(i) = types.at<int>(i) == 1 ? 1 : 0;
  }
  // The grid's fold assignment (by scene variant, stratified by type); fold 0 against the rest is
  // a two-way split, so reduce_folds fits fold 0's reduction (and a small one for the other side,
  // unused).
  const ensemble::Grid& grid = thesis_grid();
  std::vector<int> two_way = ensemble::grouped_stratified_folds(types, train.groups, grid.folds, grid.seed);
  for (int& f : two_way) f = f == 0 ? 0 : 1;
  const auto reduced = ensemble::reduce_folds(features, two_way, 2, grid.retained_variance);
  FeatureFold ff;
  for (const auto& per_fold : reduced) ff.by_retained.push_back(per_fold[0]);
  ff.type1 = type1;
  ff.groups = train.groups;
  return &(cache[kind] = std::move(ff));
}

void BM_GridFold(benchmark::State& state, ensemble::FeatureKind kind, std::size_t retained_index,
                 ensemble::ClassifierSpec spec) {
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  std::string error;
  const FeatureFold* ff = feature_fold(kind, &error);
  if (ff == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const ensemble::ReducedFold& fold = ff->by_retained[retained_index];
  ensemble::CvResult r;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = ensemble::cross_validate({fold}, ff->type1, spec, thesis_grid().seed, ff->groups);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // No DoNotOptimize on the double: with this GCC and Google Benchmark 1.7 its "+m,r"
    // constraint wrote a general register's bits back into it. The result is used below.
    benchmark::ClobberMemory();
  }
  seconds /= static_cast<double>(state.iterations());
  state.counters["dims"] = r.dims;
  state.counters["f05"] = r.mean.f05;
  state.counters["train_rows"] = fold.train.rows;
  // One (type, fold) problem's seconds times the grid's 30: core-seconds in the whole grid.
  state.counters["grid_core_s"] =
      seconds * static_cast<double>(thesis_grid().types.size()) * static_cast<double>(thesis_grid().folds);
}

}  // namespace

int main(int argc, char** argv) {
  const ensemble::Grid& grid = thesis_grid();
  for (ensemble::FeatureKind kind : grid.features) {
    for (std::size_t p = 0; p < grid.retained_variance.size(); ++p) {
      for (const auto& spec : grid.classifiers) {
        const std::string name = "Grid/" + ensemble::to_string(kind) + "-" +
                                 std::to_string(static_cast<int>(std::lround(grid.retained_variance[p] * 100))) + "/" +
                                 spec.name();
        benchmark::RegisterBenchmark(name.c_str(), BM_GridFold, kind, p, spec)
            ->Iterations(1)
            ->UseRealTime()
            ->Unit(benchmark::kSecond);
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
