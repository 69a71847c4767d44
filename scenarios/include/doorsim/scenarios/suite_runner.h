#pragma once
// Running a suite: every view rendered, put through the sensor model, the detector and the
// ensemble, and scored; parallel over views, deterministic whatever the thread count. A run can
// take one shard of the views (index % N == I) so that many machines share a suite; each shard
// writes OUT/shard-I-of-N.jsonl, and merging the shard files gives the report a single run gives,
// byte for byte. Finished views are kept in OUT/.views/ as they complete, so an interrupted run
// resumes where it stopped.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>
#include <vector>

#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenarios/suite_report.h"
#include "doorsim/scenarios/view_result.h"

namespace doorsim::scenarios {

struct RunOptions {
  int jobs = 2;
  int shard = 0, shard_count = 1;
  std::string filter;  ///< scenario name glob
  std::string model;   ///< what the report calls the model ("default" or the file given)
  /// Identifies the program and model file that made the results (the CLI: a hash of both
  /// files): part of every view record's fingerprint (scenario_fingerprints), so a rebuilt
  /// doorsim or ensemble runs every view again.
  std::string fingerprint;
  /// Written in the shard header and checked by merge_shards: the program's version string and
  /// the hash of the ensemble file (16 hex digits).
  std::string program_version;
  std::string model_hash;
  bool triage = true;  ///< write OUT/triage/<scenario>_v<view>/ for every view with a false positive
};

struct ShardOutput {
  std::vector<ViewResult> views;  ///< sorted by view index
  int resumed = 0;                ///< views an earlier, interrupted run had finished
  int redone = 0;                 ///< views with a record of other inputs (or a damaged one): run again
  double seconds = 0;
  std::filesystem::path shard_file;
};

using RunProgress = std::function<void(int done, int total)>;

/// The fingerprint each scenario's view records carry (16 hex digits, one per scenario): a hash
/// of the suite's text with its detector parameters and generator configs (SuiteSpec::hash), the
/// sensor profile file, the scenario's scene file (catalogue or path; inline and generated scenes
/// are in the suite's text), the model name, `options.fingerprint`, this program's executable
/// and the triage setting. A record with another fingerprint is not reused: the view runs again
/// and counts in ShardOutput::redone.
std::vector<std::string> scenario_fingerprints(const SuiteSpec& suite, const RunOptions& options);

ShardOutput run_suite(const SuiteSpec& suite, const ensemble::StackedEnsemble& model, const RunOptions& options,
                      const std::filesystem::path& out, const RunProgress& progress = {});

/// The hash of what the suite reads besides its own text (SuiteSpec::hash): the sensor profile
/// file and every scenario's scene file. Shards agree on it or do not merge.
std::string inputs_fingerprint(const SuiteSpec& suite);

/// Writes OUT/shard-I-of-N.jsonl (I, N from `options`): a header line (format doorsim.shard/1,
/// suite, suite_hash, inputs_hash, program, model_hash, shard, shard_count, filter, model, views)
/// and one view record per line.
/// `doorsim merge` writes the merged views this way as shard-0-of-1.jsonl, so a merged folder
/// holds the view records a single run's does. Returns the file.
/// Reads a shard file's header line (`doorsim.shard/1`) from `in`, opened on `file`; anything else
/// is an InputError naming the file.
nlohmann::json read_shard_header(std::istream& in, const std::filesystem::path& file);

std::filesystem::path write_shard_file(const SuiteSpec& suite, const RunOptions& options, const std::vector<ViewResult>& views,
                                       const std::filesystem::path& out);

/// What the merging program expects of every shard: its own version string and, when the model
/// file the shards name is at hand, that file's hash (`model_hash(model)` returns it, or empty:
/// then the shards need only agree with each other).
struct ShardExpectation {
  std::string program_version;
  std::function<std::string(const std::string& model)> model_hash;
};

/// Reads shard files (OUT/shard-I-of-N.jsonl) from the folders, checks that they are the shards
/// of one run of `suite` (same suite text, inputs hash, shard count, filter, model and model
/// hash), made by this program version and model (`expect`), and that none is missing or
/// repeated; returns every view sorted, and the filter, model and model hash they used. Copies their triage
/// folders into `out`. Any inconsistency is an InputError naming the file, the key and the value.
std::vector<ViewResult> merge_shards(const SuiteSpec& suite, const std::vector<std::filesystem::path>& dirs,
                                     const std::filesystem::path& out, const ShardExpectation& expect,
                                     std::string* filter, std::string* model, std::string* model_hash = nullptr);

}  // namespace doorsim::scenarios
