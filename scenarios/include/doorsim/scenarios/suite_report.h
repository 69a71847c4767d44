#pragma once
// Aggregating a suite's view results into per-scenario and per-suite scores, checking the gates,
// and writing the reports: report.json (everything), junit.xml (one test case per scenario, failing
// with the reason when a gate fails), summary.md (what a person reads first), views.csv (per view),
// heat maps of recall and false positives over distance × yaw for sweeps, and the triage list.
// Every report splits the totals by provenance (ScenarioSpec::provenance), by handle kind and by
// finish (ViewResult::handles), each rate with its Clopper–Pearson bounds and the counts it rests on.
// Everything here is a function of the suite and the sorted view results only, so shards merged
// give the same bytes as a single run.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "doorsim/scenarios/suite.h"
#include "doorsim/scenarios/view_result.h"

namespace doorsim::scenarios {

struct GateCheck {
  std::string gate;  ///< "max_fp_rate", ...
  double limit = 0;
  double value = 0;  ///< what was compared with the limit (the upper bound for max_fp_rate)
  bool pass = true;
  std::string reason;  ///< one line: why it failed, or what it measured
};

/// The handles of one fixture kind or one finish within a group of views.
struct HandleGroupStats {
  std::string name;  ///< the kind ("lever") or finish ("chrome")
  int views = 0;     ///< views with at least one such handle in view
  int handles = 0;   ///< such handles in view, summed over views
  int found = 0;
  std::map<std::string, int> misses_by_cause;
  double recall = 0, recall_lower95 = 0, recall_upper95 = 0;  ///< found / handles; one-sided 95% Clopper–Pearson bounds
};

struct GroupStats {
  std::string name;
  int views = 0, handles = 0, tp = 0, fp = 0, fp_views = 0, wrong_type = 0, misses = 0, unsure = 0, accepted = 0;
  /// Candidates outside the operating envelope (never accepted; neither answers nor false
  /// positives), views with any, and handles in the image beyond the envelope (not in `handles`).
  int out_of_envelope = 0, out_of_envelope_views = 0, handles_beyond_envelope = 0;
  std::map<std::string, int> fp_by_hit;
  std::map<std::string, int> misses_by_cause;  ///< see ViewResult::miss_causes
  double fp_rate = 0, fp_rate_upper95 = 0;  ///< views with a false positive / views; Clopper–Pearson
  double recall = 0, recall_lower95 = 0, recall_upper95 = 0;
  double wrong_type_rate = 0;  ///< wrong-type / (true positives + wrong-type)
  double grasp_median_m = 0, grasp_p95_m = 0;
  int side_checked = 0, side_correct = 0;
  double side_accuracy = 0;
  std::map<std::string, HandleGroupStats> by_kind, by_finish;  ///< from ViewResult::handles
  std::vector<GateCheck> gates;
  bool pass = true;
};

struct SuiteReport {
  std::string suite, sensor, model;
  std::uint64_t seed = 0;
  std::string filter;
  std::vector<GroupStats> scenarios;  ///< in suite order (those with views)
  GroupStats total;                   ///< all views; the suite's gates
  /// All views of the scenarios of one provenance (ScenarioSpec::provenance), in the order train,
  /// val, test, unseen, then any other tag alphabetically; only tags with views. No gates.
  std::vector<GroupStats> by_provenance;
  bool pass = true;
};

/// `views` sorted by view index. The model string is what the report names (the suite's or the
/// command line's, not a resolved absolute path).
SuiteReport build_report(const SuiteSpec& suite, const std::vector<ViewResult>& views, const std::string& model,
                         const std::string& filter);

/// The command that reproduces a view: `doorsim detect --scene ... --approach ... --seed ...`.
std::string reproduce_command(const SuiteSpec& suite, const ScenarioSpec& scenario, const ViewResult& view,
                              const std::string& model, const std::string& out_dir);

/// Writes report.json, junit.xml, summary.md, views.csv and heat maps (heatmap_<scenario>_recall.png,
/// heatmap_<scenario>_fp.png) into `out`, atomically. Returns summary.md's text.
std::string write_reports(const SuiteReport& report, const SuiteSpec& suite, const std::vector<ViewResult>& views,
                          const std::filesystem::path& out);

}  // namespace doorsim::scenarios
