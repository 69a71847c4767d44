#pragma once
// The default ensemble: built on first use (or by `doorsim ensemble`) from the default dataset
// and the configuration the ensemble protocol chose; what commands use when no model is given.
#include <filesystem>
#include <string>

#include "doorsim/ensemble/ensemble_protocol.h"

namespace doorsim::tools {

/// Generates the dataset (resuming an interrupted one) when `dataset` has no manifest yet, builds
/// the ensemble from `config`, writes it atomically to `out` and its evaluation beside it
/// (<out without .yml.gz>.evaluation.md). Returns the evaluation. `members_from` (may be empty):
/// an ensemble file built from this dataset with the configuration's members and seed, whose
/// trained members are taken instead of training them again (an InputError naming the file and
/// what differs otherwise).
ensemble::EnsembleEvaluation build_ensemble_file(const std::filesystem::path& config, const std::filesystem::path& dataset,
                                                 const std::filesystem::path& out, int jobs,
                                                 const std::filesystem::path& members_from = {});

/// The hash of the settings of the ensemble configuration in `config` (an InputError when it is bad).
std::string config_file_hash(const std::filesystem::path& config);
/// Why `e` is not what `config` builds, `config_hash` being config_file_hash(config): empty when
/// the hash `e` stores is that one, otherwise "built from another configuration than CONFIG
/// (stored H | the file records none; it hashes to H')".
std::string configuration_mismatch(const ensemble::StackedEnsemble& e, const std::filesystem::path& config,
                                   const std::string& config_hash);

/// The default dataset folder the default ensemble is built from.
std::filesystem::path default_dataset_dir();

/// Loads `model`, or the default ensemble when it is empty (building it first if `build_missing`;
/// otherwise a missing default is an InputError saying how to build it).
ensemble::StackedEnsemble load_model_or_default(const std::string& model, bool build_missing, int jobs);

}  // namespace doorsim::tools
