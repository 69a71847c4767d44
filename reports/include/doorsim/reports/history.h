#pragma once
// The results history: one SQLite database (C API) that `doorsim run --history FILE` adds a run
// to, and `doorsim history FILE` reads the trend from.
//
// Schema (PRAGMA user_version = kHistorySchema):
//   runs(id, date, suite, suite_hash, model, model_hash, detector_hash, version, filter, pass,
//        views, handles, tp, fp, fp_views, fp_rate, fp_upper95, recall, recall_lower95,
//        recall_upper95, wrong_type, misses, unsure, grasp_median_m, grasp_p95_m, side_checked,
//        side_correct, side_accuracy)
//   groups(run_id, kind ('scenario' | 'provenance'), name, the same figures as runs, pass)
//   gates(run_id, scope ('suite' or the scenario), gate, limit_value, value, pass, reason)
// A run is written in one transaction (BEGIN IMMEDIATE … COMMIT): a killed run leaves no half
// row. A database of a newer schema, a locked one (after a 2 s busy timeout), or a file that is
// not a database is an InputError naming the file, and nothing is written.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "doorsim/scenarios/suite_report.h"

namespace doorsim::reports {

inline constexpr int kHistorySchema = 1;

/// What identifies a run besides its figures.
struct RunIdentity {
  std::string date;           ///< UTC, ISO 8601 ("2024-05-01T12:00:00Z")
  std::string suite_hash;     ///< SuiteSpec::hash (suite text and detector parameters file)
  std::string model_hash;     ///< the ensemble file's fingerprint
  std::string detector_hash;  ///< the detector parameters file's fingerprint, "defaults" when none
  std::string version;        ///< the program's version (git describe at build time)
};

/// One recorded run as read back: its identity and the suite totals.
struct HistoryRow {
  std::int64_t id = 0;
  RunIdentity identity;
  std::string suite, model, filter;
  bool pass = false;
  int views = 0, handles = 0, tp = 0, fp = 0, fp_views = 0, side_checked = 0;
  double fp_rate = 0, fp_upper95 = 0, recall = 0, recall_lower95 = 0, grasp_median_m = 0, grasp_p95_m = 0,
         side_accuracy = 0;
};

/// The current time as UTC ISO 8601.
std::string utc_now_iso8601();

/// Fails as record_run would on a database of a newer schema, a locked one or a file that is not
/// one, without writing anything: checked before a long run, so it does not fail only at the end.
/// A missing file is fine (record_run creates it).
void check_history(const std::filesystem::path& db);

/// The `PRAGMA synchronous` level of a connection opened as record_run opens one (2: FULL, every
/// commit synced to disk): what makes a recorded run survive a crash. Creates a missing file.
int history_write_synchronous(const std::filesystem::path& db);

/// Adds a run to the database (created with the current schema when new); returns its id.
std::int64_t record_run(const std::filesystem::path& db, const RunIdentity& identity, const scenarios::SuiteReport& report);

/// Recorded runs, oldest first; only those of `suite` unless it is empty.
std::vector<HistoryRow> read_history(const std::filesystem::path& db, const std::string& suite = "");

/// The trend as a text table: date, version, model hash, FP views, FP upper bound, recall,
/// recall lower bound, grasp median/p95, side, pass ("–" where undefined).
std::string history_table(const std::vector<HistoryRow>& rows);

}  // namespace doorsim::reports
