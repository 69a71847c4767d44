#include "default_ensemble.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/classify_candidates.h"
#include "doorsim/scenarios/dataset.h"

namespace doorsim::tools {
namespace fs = std::filesystem;

fs::path default_dataset_dir() { return data_dir() / "out" / "datasets" / "default"; }

ensemble::EnsembleEvaluation build_ensemble_file(const fs::path& config, const fs::path& dataset, const fs::path& out,
                                                 int jobs, const fs::path& members_from) {
  const ensemble::EnsembleConfig c = ensemble::load_ensemble_config(config);
  if (!fs::exists(dataset / "manifest.csv")) {  // written last: its presence means complete
    spdlog::info("ensemble: generating the dataset {} (default config)", dataset.string());
    scenarios::generate_dataset(scenarios::load_dataset_config(scenarios::default_dataset_config()), dataset, jobs, {},
                                DOORSIM_VERSION);
  }
  std::optional<ensemble::StackedEnsemble> source;
  if (!members_from.empty()) {
    source = ensemble::StackedEnsemble::load(members_from, dataset / "manifest.csv");  // this dataset's, or an InputError
    if (source->members().specs() != c.members) {
      throw InputError(members_from.string(), "members", ensemble::member_ids(source->members().specs()),
                       "not the members of " + config.string() + " (" + ensemble::member_ids(c.members) + ")");
    }
    if (source->seed() != c.seed) {
      throw InputError(members_from.string(), "seed", std::to_string(source->seed()),
                       fmt::format("not the seed of {} ({}): its members would be others", config.string(), c.seed));
    }
    if (source->members().pca_solver() != c.pca_solver) {
      throw InputError(members_from.string(), "pca_solver", to_string(source->members().pca_solver()),
                       fmt::format("not the pca_solver of {} ({}): its members would be others", config.string(),
                                   to_string(c.pca_solver)));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (source) spdlog::info("ensemble: the stacking MLPs from {}, on the members of {}", config.string(), members_from.string());
  else spdlog::info("ensemble: training {} members and the stacking MLP from {}", c.members.size(), config.string());
  // Margins for the pipeline as it runs: with the geometry checks of the detector the dataset's
  // candidates came from (its detector.yaml, or the defaults).
  const bool own_detector = fs::exists(dataset / scenarios::kDatasetDetectorFile);
  if (own_detector) spdlog::info("ensemble: the geometry checks of {}", (dataset / scenarios::kDatasetDetectorFile).string());
  const ensemble::DatasetSplits splits =
      ensemble::load_splits(dataset, scenarios::dataset_geometry_veto(dataset),
                            std::any_of(c.members.begin(), c.members.end(),
                                        [](const ensemble::MemberSpec& m) { return ensemble::uses_height(m.feature); }));
  ensemble::EnsembleEvaluation ev;
  const ensemble::StackedEnsemble e = ensemble::build_ensemble(splits, c, &ev, source ? &source->members() : nullptr);
  e.save(out);
  std::string stem = out.filename().string();
  for (const char* ext : {".gz", ".yml"})
    if (stem.size() > std::strlen(ext) && stem.compare(stem.size() - std::strlen(ext), std::strlen(ext), ext) == 0)
      stem.resize(stem.size() - std::strlen(ext));
  write_text_atomically(out.parent_path() / (stem + ".evaluation.md"),
                        fmt::format("# Ensemble {}\n\nBuilt from {} on {} in {:.1f} s, with the geometry checks of {}.\n\n{}",
                                    out.filename().string(), config.string(), dataset.string(),
                                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                                    own_detector ? "the dataset's detector.yaml" : "the default detector",
                                    ev.markdown));
  return ev;
}

std::string config_file_hash(const fs::path& config) {
  return ensemble::ensemble_config_hash(ensemble::load_ensemble_config(config));
}

std::string configuration_mismatch(const ensemble::StackedEnsemble& e, const fs::path& config, const std::string& config_hash) {
  if (e.config_hash() == config_hash) return {};
  return fmt::format("built from another configuration than {} ({}; it hashes to {})", config.string(),
                     e.config_hash().empty() ? "the file records none" : "stored " + e.config_hash(), config_hash);
}

ensemble::StackedEnsemble load_model_or_default(const std::string& model, bool build_missing, int jobs) {
  if (!model.empty()) return ensemble::StackedEnsemble::load(model);
  const fs::path file = ensemble::default_ensemble_path(), config = ensemble::default_ensemble_config();
  if (!fs::exists(file)) {
    if (!build_missing) {
      throw InputError(file.string(), "--model", "", "no default ensemble yet: build it with `doorsim ensemble` or give --model");
    }
    spdlog::info("no default ensemble at {}: building it (a few minutes, once)", file.string());
  } else {
    ensemble::StackedEnsemble e = ensemble::StackedEnsemble::load(file);
    // DOORSIM_ENSEMBLE names a file of the user's own: whatever configuration it was built from.
    if (const char* env = std::getenv("DOORSIM_ENSEMBLE"); env && *env) return e;
    // A default built before its configuration changed is not the default: never run it silently.
    const std::string mismatch = configuration_mismatch(e, config, config_file_hash(config));
    if (mismatch.empty()) return e;
    if (!build_missing) {
      throw InputError(file.string(), "config_hash", e.config_hash().empty() ? "none" : e.config_hash(),
                       "the default ensemble was " + mismatch + ": rebuild it with `doorsim ensemble`, or give --model");
    }
    spdlog::info("the default ensemble {} was {}: rebuilding it (a few minutes, once)", file.string(), mismatch);
  }
  build_ensemble_file(config, default_dataset_dir(), file, jobs);
  return ensemble::StackedEnsemble::load(file);
}

}  // namespace doorsim::tools
