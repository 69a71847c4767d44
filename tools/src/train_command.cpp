// doorsim train: the thesis's grid of binary classifiers, cross-validated on a dataset's training split.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

#include "commands.h"
#include "doorsim/ensemble/model_file.h"
#include "doorsim/ensemble/training_run.h"
#include <opencv2/imgcodecs.hpp>

namespace doorsim::tools {

void add_train_command(CLI::App& app, Runner& run) {
  auto data = std::make_shared<std::string>();
  auto grid = std::make_shared<std::string>("quick");
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(2);
  auto save_best = std::make_shared<bool>(false);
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
  cmd->callback([&run, data, grid, out, jobs, save_best] {
    run = [data, grid, out, jobs, save_best] {
      const ensemble::Grid g = ensemble::load_grid(*grid);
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
        std::vector<cv::Mat> images;
        for (const auto& f : split.files) images.push_back(cv::imread((std::filesystem::path(*data) / f).string(), cv::IMREAD_GRAYSCALE));
        const auto model = ensemble::TrainedModel::train(images, split.types, t, best->feature, best->retained_variance,
                                                         best->classifier, g.seed,
                                                         ensemble::file_hash(std::filesystem::path(*data) / "manifest.csv"));
        const auto file = std::filesystem::path(*out) / fmt::format("model_type{}.yml.gz", t);
        model.save(file);
        std::cout << fmt::format("    saved {}: {:.1f} kB on disk, {:.1f} kB in memory\n", file.string(),
                                 std::filesystem::file_size(file) / 1024.0, model.memory_bytes() / 1024.0);
      }
      return 0;
    };
  });
}

}  // namespace doorsim::tools
