// doorsim train: the thesis's grid of binary classifiers, cross-validated on a dataset's training split.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "commands.h"
#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/ensemble/model_file.h"
#include "doorsim/ensemble/training_run.h"
#include "doorsim/scenarios/classify_candidates.h"
#include <opencv2/imgcodecs.hpp>

namespace doorsim::tools {

namespace {

void run_protocol(const std::string& data, const std::vector<ensemble::ConfigResult>& grid, std::uint64_t seed,
                  const std::string& out) {
  ensemble::ProtocolOptions o;
  o.seed = seed;
  const bool height = std::any_of(grid.begin(), grid.end(), [](const ensemble::ConfigResult& c) { return ensemble::uses_height(c.feature); });
  const ensemble::DatasetSplits splits = ensemble::load_splits(data, scenarios::dataset_geometry_veto(data), height);
  const auto r = ensemble::run_ensemble_protocol(splits, grid, o, out, [](const std::string& stage) {
    std::fprintf(stderr, "doorsim: ensemble: %s\n", stage.c_str());
  });
  std::cout << "ensemble protocol: reports in " << out << "/ (selection.md, stacking.md, evaluation.md)\n";
  for (const auto& s : r.selection) {
    std::cout << fmt::format("  type {}: {} of the top {} not significantly worse than the best (Tukey, paired folds); chosen {}\n", s.type, s.not_worse.size(),
                             s.top.size(), s.top[s.chosen].id());
  }
  const auto& c = r.candidates[r.chosen];
  std::cout << fmt::format("  stacking: {} of {} candidates not significantly worse than the best; chosen {} (F0.5 {:.3f} ± {:.3f} on val folds)\n",
                           r.not_worse.size(), r.candidates.size(), c.id(), c.mean_f05, c.std_f05);
  std::cout << fmt::format("  test split: F0.5 {:.3f} (argmax), {:.3f} at the safety operating point; Type 1 precision "
                           "{:.4f}, Type 2 precision {:.4f}\n",
                           r.evaluation.argmax.macro.f05, r.evaluation.operating.macro.f05,
                           r.evaluation.operating.per_type_metrics[1].ppv, r.evaluation.operating.per_type_metrics[2].ppv);
  std::cout << "  configuration: " << out << "/ensemble.yaml; ensemble: " << out << "/ensemble.yml.gz\n";
}

}  // namespace

void add_train_command(CLI::App& app, Runner& run) {
  auto data = std::make_shared<std::string>();
  auto grid = std::make_shared<std::string>("quick");
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(2);
  auto save_best = std::make_shared<bool>(false);
  auto with_ensemble = std::make_shared<bool>(false);
  auto grid_results = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Cross-validate a grid of binary classifiers (feature x PCA x classifier, per type) on a dataset's "
               "training split: results.csv, summary.csv, tables.md, misclassified.csv");
  cmd->add_option("--data", *data, "Dataset folder (from `doorsim dataset`)")->required();
  cmd->add_option("--grid", *grid, "quick, thesis, or a grid YAML")->capture_default_str();
  cmd->add_option("--out", *out, "Output folder")->required();
  cmd->add_option("--jobs", *jobs, "Worker threads")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_flag("--save-best", *save_best,
                "Retrain each type's best configuration on the whole training split and save it as "
                "OUT/model_typeN.yml.gz");
  cmd->add_flag("--ensemble", *with_ensemble,
                "Then the ensemble protocol: Tukey selection, complementary sets C-1..C-4, stacking MLPs (1-11 hidden "
                "layers) on the val split, safety margins, test evaluation: selection.md, stacking.md, evaluation.md, "
                "ensemble.yaml, ensemble.yml.gz");
  cmd->add_option("--grid-results", *grid_results,
                  "With --ensemble: take the grid from this earlier `doorsim train` output folder instead of running it (it must have been run on --data: its dataset.yaml is checked)");
  cmd->callback([&run, data, grid, out, jobs, save_best, with_ensemble, grid_results] {
    run = [data, grid, out, jobs, save_best, with_ensemble, grid_results] {
      const ensemble::Grid g = ensemble::load_grid(*grid);
      if (!grid_results->empty()) {
        if (!*with_ensemble) throw InputError("command line", "--grid-results", *grid_results, "only with --ensemble");
        // The grid's folds and misclassified images are of one dataset: this one, or refuse.
        ensemble::verify_grid_dataset(*grid_results, std::filesystem::path(*data) / "manifest.csv");
        run_protocol(*data, ensemble::read_grid_results(*grid_results), g.seed, *out);
        return 0;
      }
      const bool tty = isatty(fileno(stderr));
      std::mutex m;
      int last_tenth = -1;
      const auto progress = [&](int done, int total) {
        std::lock_guard<std::mutex> lock(m);
        if (tty) {
          std::fprintf(stderr, "\r%d/%d configurations", done, total);
          if (done == total) std::fprintf(stderr, "\n");
        } else if (10 * done / total != last_tenth) {
          last_tenth = 10 * done / total;
          std::fprintf(stderr, "doorsim: train: %d/%d configurations\n", done, total);
        }
      };
      const auto results = ensemble::run_grid(*data, g, *out, *jobs, progress);
      std::cout << fmt::format("{} configurations, {}-fold cross-validation on {}/train; reports in {}/\n",
                               results.size(), g.folds, *data, *out);
      for (int t : g.types) {
        const ensemble::ConfigResult* best = nullptr;
        for (const auto& r : results)
          if (r.type == t && (!best || r.mean_f05 > best->mean_f05)) best = &r;
        if (!best) continue;
        std::cout << fmt::format("  type {}: best {}-{} {}: F0.5 {:.3f} ± {:.3f} (PPV {:.3f}, TPR {:.3f})\n", t,
                                 ensemble::to_string(best->feature), static_cast<int>(best->retained_variance * 100),
                                 best->classifier.name(), best->mean_f05, best->std_f05, best->mean_ppv, best->mean_tpr);
        if (!*save_best) continue;
        const ensemble::LabelledImages split = ensemble::read_split(*data, "train");
        // Every image must load (an unreadable one is an InputError naming the manifest and the
        // image), as the grid's folds require: none is trained on as an empty matrix.
        const std::vector<cv::Mat> images = ensemble::uses_height(best->feature)
                                                ? ensemble::read_images_with_height(*data, split.files)
                                                : ensemble::read_images(*data, split.files);
        const auto model = ensemble::TrainedModel::train(images, split.types, t, best->feature, best->retained_variance,
                                                         best->classifier, g.seed,
                                                         ensemble::file_hash(std::filesystem::path(*data) / "manifest.csv"));
        const auto file = std::filesystem::path(*out) / fmt::format("model_type{}.yml.gz", t);
        model.save(file);
        std::cout << fmt::format("    saved {}: {:.1f} kB on disk, {:.1f} kB in memory\n", file.string(),
                                 std::filesystem::file_size(file) / 1024.0, model.memory_bytes() / 1024.0);
      }
      if (*with_ensemble) run_protocol(*data, results, g.seed, *out);
      return 0;
    };
  });
}

}  // namespace doorsim::tools
