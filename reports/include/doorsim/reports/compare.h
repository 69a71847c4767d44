#pragma once
// Two runs of one suite compared view by view: which views gained or lost a false positive,
// which handles were newly missed or newly found, wrong-type and grasp-error changes; totals per
// scenario and per provenance; McNemar's exact test on the paired views (false-positive views)
// and on the paired handles (found or not). A change that fixes ten views and breaks ten others
// shows as twenty changed views here, not as no change.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "doorsim/reports/mcnemar.h"
#include "doorsim/reports/run_folder.h"
#include "doorsim/scenarios/view_result.h"

namespace doorsim::reports {

struct CompareOptions {
  double grasp_threshold_m = 0.01;  ///< a grasp error change larger than this is reported
  int max_new_fp_views = 0;         ///< more views gaining a false positive fail the comparison
  double alpha = 0.05;              ///< a recall drop with McNemar p < alpha fails it
};

/// A handle whose outcome changed: the cause of the miss on the side that missed it.
struct HandleChange {
  std::string name, kind, finish;
  std::string miss_cause;  ///< why the run that missed it missed it
};

struct GraspChange {
  std::string handle;
  double base_m = 0, new_m = 0;  ///< grasp point error in each run (found in both)
};

/// One view whose outcome differs between the runs.
struct ViewChange {
  int view = 0;
  std::string scenario, provenance;
  int pose = 0, repeat = 0;
  double distance_m = 0, lateral_m = 0, yaw_deg = 0;
  std::uint64_t sensor_seed = 0;
  int base_fp = 0, new_fp = 0;
  std::vector<std::string> base_fp_hits, new_fp_hits;
  std::vector<HandleChange> newly_missed, newly_found;
  int base_wrong_type = 0, new_wrong_type = 0;
  std::vector<GraspChange> grasp_changes;  ///< beyond the threshold, either way
  std::string base_triage, new_triage;     ///< triage folders (relative to each run folder)

  bool gained_fp() const { return base_fp == 0 && new_fp > 0; }
  bool lost_fp() const { return base_fp > 0 && new_fp == 0; }
  /// Gained a false positive, missed a handle BASE found, more wrong types, or a grasp error
  /// grown beyond the threshold.
  bool worse() const;
  /// Lost a false positive, found a handle BASE missed, fewer wrong types, or a grasp error
  /// shrunk beyond the threshold (a view can be both worse and better).
  bool better() const;
};

/// Paired totals of one group of views (a scenario, a provenance tag, or all).
struct GroupComparison {
  std::string name;
  int views = 0;
  int base_fp_views = 0, new_fp_views = 0, gained_fp = 0, lost_fp = 0;
  int handles = 0;  ///< handles paired (in view in either run; not in view counts as not found)
  int base_found = 0, new_found = 0, newly_missed = 0, newly_found = 0;
  int base_wrong_type = 0, new_wrong_type = 0;
  int grasp_worse = 0, grasp_better = 0;
  int worse_views = 0, better_views = 0;
  McNemar fp_test;      ///< b = lost FP views, c = gained FP views
  McNemar recall_test;  ///< b = newly missed handles, c = newly found handles
  double base_recall() const { return handles ? static_cast<double>(base_found) / handles : 0.0; }
  double new_recall() const { return handles ? static_cast<double>(new_found) / handles : 0.0; }
};

struct Comparison {
  std::string suite;
  std::string base_dir, new_dir;
  std::string base_suite_hash, new_suite_hash, base_model, new_model;
  CompareOptions options;
  GroupComparison total;
  std::vector<GroupComparison> by_scenario, by_provenance;
  std::vector<ViewChange> changes;  ///< every view that changed, in view order
  bool fp_fail = false;             ///< more than max_new_fp_views views gained a false positive
  bool recall_fail = false;         ///< recall dropped with p < alpha
  bool pass() const { return !fp_fail && !recall_fail; }
  std::vector<std::string> reasons;  ///< one line per failure
};

/// Views of the two runs paired by index. Both lists sorted by view index; they must hold the
/// same views (index, scenario, pose, repeat and sensor seed), else an InputError naming
/// `new_label` (the file the NEW views came from) and the first view that differs.
/// `provenance`: scenario → tag (missing: "unseen").
Comparison compare_views(const std::vector<scenarios::ViewResult>& base, const std::vector<scenarios::ViewResult>& now,
                         const std::map<std::string, std::string>& provenance, const CompareOptions& options,
                         const std::string& base_label = "BASE", const std::string& new_label = "NEW");

/// Two run folders: same suite (report.json "suite") and the same views, else an InputError.
Comparison compare_runs(const RunFolder& base, const RunFolder& now, const CompareOptions& options);

}  // namespace doorsim::reports
