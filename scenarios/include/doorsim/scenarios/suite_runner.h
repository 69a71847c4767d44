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
  /// Identifies the program and model file that made the results: finished views of an earlier
  /// run are reused only when it matches (a rebuilt doorsim or ensemble runs every view again;
  /// the suite's detector parameters are in SuiteSpec::hash).
  std::string fingerprint;
  bool triage = true;  ///< write OUT/triage/<scenario>_v<view>/ for every view with a false positive
};

struct ShardOutput {
  std::vector<ViewResult> views;  ///< sorted by view index
  int resumed = 0;                ///< views an earlier, interrupted run had finished
  double seconds = 0;
  std::filesystem::path shard_file;
};

using RunProgress = std::function<void(int done, int total)>;

ShardOutput run_suite(const SuiteSpec& suite, const ensemble::StackedEnsemble& model, const RunOptions& options,
                      const std::filesystem::path& out, const RunProgress& progress = {});

/// Writes OUT/shard-I-of-N.jsonl (I, N from `options`): a header line (format doorsim.shard/1,
/// suite, suite_hash, shard, shard_count, filter, model, views) and one view record per line.
/// `doorsim merge` writes the merged views this way as shard-0-of-1.jsonl, so a merged folder
/// holds the view records a single run's does. Returns the file.
/// Reads a shard file's header line (`doorsim.shard/1`) from `in`, opened on `file`; anything else
/// is an InputError naming the file.
nlohmann::json read_shard_header(std::istream& in, const std::filesystem::path& file);

std::filesystem::path write_shard_file(const SuiteSpec& suite, const RunOptions& options, const std::vector<ViewResult>& views,
                                       const std::filesystem::path& out);

/// Reads shard files (OUT/shard-I-of-N.jsonl) from the folders, checks that they are the shards
/// of one run of `suite` (same suite text, shard count, filter and model) and that none is missing
/// or repeated; returns every view sorted, and the filter and model they used. Copies their triage
/// folders into `out`. Any inconsistency is an InputError naming the file.
std::vector<ViewResult> merge_shards(const SuiteSpec& suite, const std::vector<std::filesystem::path>& dirs,
                                     const std::filesystem::path& out, std::string* filter, std::string* model);

}  // namespace doorsim::scenarios
