// doorsim ensemble: build an ensemble file from a configuration (by default the default ensemble).
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "commands.h"
#include "doorsim/core/input_error.h"
#include "default_ensemble.h"

namespace doorsim::tools {

void add_ensemble_command(CLI::App& app, Runner& run) {
  auto config = std::make_shared<std::string>(ensemble::default_ensemble_config().string());
  auto data = std::make_shared<std::string>(default_dataset_dir().string());
  auto out = std::make_shared<std::string>(ensemble::default_ensemble_path().string());
  auto jobs = std::make_shared<int>(2);
  auto if_missing = std::make_shared<bool>(false);
  auto members_from = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "ensemble", "Build a stacked ensemble from a configuration (members, hidden layers, seed): the members on "
                  "the dataset's train split, the MLP and the safety margins on val, the evaluation on test. "
                  "Without options: the default ensemble, from the default dataset (generated if missing)");
  cmd->add_option("--config", *config, "Ensemble configuration YAML (as `doorsim train --ensemble` writes it)")
      ->capture_default_str();
  cmd->add_option("--data", *data, "Dataset folder (generated with the default dataset config if it has no manifest)")
      ->capture_default_str();
  cmd->add_option("--out", *out, "Ensemble file to write")->capture_default_str();
  cmd->add_option("--jobs", *jobs, "Worker threads (the result does not depend on it)")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_flag("--if-missing", *if_missing, "Do nothing when the output file exists and was built from this dataset and this configuration (the manifest and configuration hashes it stores); rebuild it when it was not");
  cmd->add_option("--members-from", *members_from,
                  "An ensemble file built from this dataset with the configuration's members and seed: take its trained "
                  "members instead of training them again (the same file, bit for bit, in a fraction of the time; for "
                  "trying stacking options: hidden_layers, min_precision, folds, repeats, nested_margins, size_inputs, edge_input, kind_margins)");
  cmd->callback([&run, config, data, out, jobs, if_missing, members_from] {
    run = [config, data, out, jobs, if_missing, members_from] {
      if (*if_missing && std::filesystem::exists(*out)) {
        const std::filesystem::path manifest = std::filesystem::path(*data) / "manifest.csv";
        if (!std::filesystem::exists(manifest)) {
          std::cout << "ensemble " << *out << " exists: kept (its dataset " << *data
                    << " is not there to verify it against; run without --if-missing to rebuild it)\n";
          return 0;
        }
        const std::string want = config_file_hash(*config);  // a bad configuration: exit 2, whatever the file holds
        std::optional<ensemble::StackedEnsemble> kept;
        try {
          kept = ensemble::StackedEnsemble::load(*out, manifest);
        } catch (const InputError& e) {
          // Another dataset (or an unreadable, older or corrupted file): not the ensemble asked for.
          std::cout << "ensemble " << *out << " is not this dataset's: " << e.what() << "; rebuilding it\n";
        }
        if (kept) {
          const std::string mismatch = configuration_mismatch(*kept, *config, want);
          if (mismatch.empty()) {
            std::cout << "ensemble " << *out << " exists, built from " << manifest.string() << " and " << *config
                      << ": kept (run without --if-missing to rebuild it)\n";
            return 0;
          }
          // Built before the configuration changed (or before files recorded it): not this one.
          std::cout << "ensemble " << *out << " was " << mismatch << ": rebuilding it\n";
        }
      }
      const auto ev = build_ensemble_file(*config, *data, *out, *jobs, *members_from);
      std::cout << fmt::format("ensemble written to {} ({:.1f} MB)\n", *out, std::filesystem::file_size(*out) / 1e6);
      std::cout << fmt::format("  test split: F0.5 {:.3f} (argmax), {:.3f} at the safety operating point\n",
                               ev.argmax.macro.f05, ev.operating.macro.f05);
      for (int t = 1; t < 3; ++t) {
        std::cout << fmt::format("  Type {}: precision {:.4f}, recall {:.3f} at the operating point (argmax {:.4f} / {:.3f})\n", t,
                                 ev.operating.per_type_metrics[t].ppv, ev.operating.per_type_metrics[t].tpr,
                                 ev.argmax.per_type_metrics[t].ppv, ev.argmax.per_type_metrics[t].tpr);
      }
      return 0;
    };
  });
}

}  // namespace doorsim::tools
