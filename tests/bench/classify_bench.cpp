// Classifying one candidate with the default ensemble (features, normalization + PCA, binary
// members, MLP), on one core. Target: <= 3 ms median. Run:
//   build/tests/bench/classify_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The default ensemble must exist (`doorsim ensemble`; DOORSIM_ENSEMBLE names another); without it the
// benchmark reports an error.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <filesystem>

#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/perception/handle_detector.h"
#include "typical_frame.h"

namespace {

using namespace doorsim;

struct Candidates {
  std::vector<cv::Mat> images;
  std::vector<cv::Mat> with_height;  ///< shadow and height image (candidate_channels), for height members
  std::vector<cv::Mat> sizes;  ///< 1×kSizeInputs each, for an ensemble with size_inputs
};

const Candidates& candidate_images() {
  static const Candidates images = [] {
    // The shadow images of the typical frame's candidates, all of them (a run classifies only
    // those of a handle's size; the cost per classified candidate is what this measures).
    const sim::Frame& f = bench::typical_frame();
    perception::DetectorParams params;
    params.images_for_unclassified = true;
    params.height_image = true;
    Candidates out;
    for (const auto& c : perception::HandleDetector(params).detect(*f.cloud_C, f.X_BC, f.intrinsics).candidates) {
      out.images.push_back(c.shadow_image);
      out.with_height.push_back(ensemble::candidate_channels(c.shadow_image, c.height_image));
      cv::Mat size(1, ensemble::kSizeInputs, CV_32F);
      ensemble::size_inputs_row(c.kind == perception::CandidateKind::kSpecular, c.extent_m.x(), c.extent_m.y(), c.extent_m.z(),
                                c.edge_distance_m, size.ptr<float>(0));
      out.sizes.push_back(size);
    }
    return out;
  }();
  return images;
}

void BM_ClassifyOneCandidate(benchmark::State& state) {
  const auto file = ensemble::default_ensemble_path();
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("no default ensemble: run `doorsim ensemble` first");
    return;
  }
  const ensemble::StackedEnsemble e = ensemble::StackedEnsemble::load(file);
  const auto& candidates = candidate_images();
  if (candidates.images.empty()) {
    state.SkipWithError("the frame gave no candidate");
    return;
  }
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % candidates.images.size();
    // A model of the height image classifies both channels (the detector makes the height image only for it).
    const auto d = e.classify({e.needs_height() ? candidates.with_height[k] : candidates.images[k]}, candidates.sizes[k]);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["members"] = static_cast<double>(e.members().specs().size());
  state.counters["memory_MB"] = e.memory_bytes() / 1e6;
  state.counters["file_MB"] = std::filesystem::file_size(file) / 1e6;
  state.SetLabel(file.filename().string());
}
BENCHMARK(BM_ClassifyOneCandidate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
