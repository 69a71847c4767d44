#include "doorsim/reports/history.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <memory>

#include "doorsim/core/input_error.h"

namespace doorsim::reports {
namespace fs = std::filesystem;
namespace {

constexpr int kBusyTimeoutMs = 2000;

// The figures a row of `runs` or `groups` holds, in column order.
constexpr const char* kFigureColumns =
    "views INTEGER, handles INTEGER, tp INTEGER, fp INTEGER, fp_views INTEGER, fp_rate REAL, fp_upper95 REAL, "
    "recall REAL, recall_lower95 REAL, recall_upper95 REAL, wrong_type INTEGER, misses INTEGER, unsure INTEGER, "
    "grasp_median_m REAL, grasp_p95_m REAL, side_checked INTEGER, side_correct INTEGER, side_accuracy REAL";
constexpr const char* kFigureNames =
    "views, handles, tp, fp, fp_views, fp_rate, fp_upper95, recall, recall_lower95, recall_upper95, wrong_type, misses, "
    "unsure, grasp_median_m, grasp_p95_m, side_checked, side_correct, side_accuracy";
constexpr int kFigureCount = 18;

// One open database; every failure is an InputError naming the file (a locked or foreign file
// is bad input, not a crash).
class Db {
 public:
  Db(const fs::path& file, bool write) : file_(file.string()) {
    if (!write && !fs::exists(file)) throw InputError(file_, "", "", "no such results history");
    const int flags = write ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(file_.c_str(), &db, flags, nullptr);
    db_.reset(db);
    if (rc != SQLITE_OK) fail(rc, "cannot open");
    sqlite3_busy_timeout(db_.get(), kBusyTimeoutMs);
    // Durable commits whatever the library's compiled-in default: with the rollback journal,
    // FULL syncs the journal and the database at every commit, so a run recorded before a crash
    // or a power cut is still there after it (and a half-written one is rolled back).
    if (write) exec("PRAGMA synchronous = FULL", "cannot set synchronous = FULL");
  }
  int synchronous() const {
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_.get(), "PRAGMA synchronous", -1, &st, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read synchronous");
    rc = sqlite3_step(st);
    const int v = rc == SQLITE_ROW ? sqlite3_column_int(st, 0) : -1;
    sqlite3_finalize(st);
    return v;
  }
  sqlite3* get() const { return db_.get(); }

  [[noreturn]] void fail(int rc, const std::string& doing) const {
    std::string what = db_ ? sqlite3_errmsg(db_.get()) : sqlite3_errstr(rc);
    const int primary = rc & 0xff;
    if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
      what = fmt::format("the database is locked by another process (waited {} s); nothing was written", kBusyTimeoutMs / 1000);
    } else if (primary == SQLITE_NOTADB) {
      what = "not a results history (not an SQLite database)";
    }
    throw InputError(file_, "", "", doing + ": " + what);
  }

  void exec(const std::string& sql, const std::string& doing) const {
    char* err = nullptr;
    const int rc = sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &err);
    sqlite3_free(err);
    if (rc != SQLITE_OK) fail(rc, doing);
  }

  int user_version() const {
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_.get(), "PRAGMA user_version", -1, &st, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read the schema version");
    rc = sqlite3_step(st);
    const int v = rc == SQLITE_ROW ? sqlite3_column_int(st, 0) : -1;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW) fail(rc, "cannot read the schema version");
    return v;
  }

  bool has_table(const std::string& name) const {
    sqlite3_stmt* st = nullptr;
    int rc = sqlite3_prepare_v2(db_.get(), "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", -1, &st, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read the schema");
    sqlite3_bind_text(st, 1, name.c_str(), -1, SQLITE_TRANSIENT);
    rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail(rc, "cannot read the schema");
    return rc == SQLITE_ROW;
  }

  const std::string& file() const { return file_; }

 private:
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  std::string file_;
  std::unique_ptr<sqlite3, Close> db_;
};

// A prepared statement with positional binding.
class Stmt {
 public:
  Stmt(const Db& db, const std::string& sql) : db_(db) {
    sqlite3_stmt* st = nullptr;
    const int rc = sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &st, nullptr);
    st_.reset(st);
    if (rc != SQLITE_OK) db.fail(rc, "cannot prepare a statement");
  }
  Stmt& text(const std::string& v) {
    sqlite3_bind_text(st_.get(), ++i_, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& integer(std::int64_t v) {
    sqlite3_bind_int64(st_.get(), ++i_, v);
    return *this;
  }
  Stmt& real(double v) {
    sqlite3_bind_double(st_.get(), ++i_, v);
    return *this;
  }
  Stmt& figures(const scenarios::GroupStats& g) {
    integer(g.views).integer(g.handles).integer(g.tp).integer(g.fp).integer(g.fp_views).real(g.fp_rate).real(g.fp_rate_upper95);
    real(g.recall).real(g.recall_lower95).real(g.recall_upper95).integer(g.wrong_type).integer(g.misses).integer(g.unsure);
    return real(g.grasp_median_m).real(g.grasp_p95_m).integer(g.side_checked).integer(g.side_correct).real(g.side_accuracy);
  }
  /// Steps once; true while there is a row.
  bool step() {
    const int rc = sqlite3_step(st_.get());
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) db_.fail(rc, "cannot write the run");
    return false;
  }
  std::string col_text(int c) const {
    const auto* t = sqlite3_column_text(st_.get(), c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t col_int(int c) const { return sqlite3_column_int64(st_.get(), c); }
  double col_real(int c) const { return sqlite3_column_double(st_.get(), c); }

 private:
  struct Finalize {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  const Db& db_;
  std::unique_ptr<sqlite3_stmt, Finalize> st_;
  int i_ = 0;
};

std::string placeholders(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += i ? ", ?" : "?";
  return s;
}

// The schema check shared by reading and writing: a newer schema is refused, an unknown one too.
void check_schema(const Db& db, int version) {
  if (version > kHistorySchema) {
    throw InputError(db.file(), "user_version", std::to_string(version),
                     fmt::format("a results history of a newer schema (this doorsim reads {}): use a newer doorsim",
                                 kHistorySchema));
  }
  if (version == 0 && db.has_table("runs")) {
    throw InputError(db.file(), "user_version", "0", "has a `runs` table but no doorsim schema version: not a results history");
  }
}

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void check_history(const fs::path& file) {
  if (!fs::exists(file)) return;
  const Db db(file, false);
  check_schema(db, db.user_version());
}

int history_write_synchronous(const fs::path& file) { return Db(file, true).synchronous(); }

std::int64_t record_run(const fs::path& file, const RunIdentity& id, const scenarios::SuiteReport& report) {
  const Db db(file, true);
  // BEGIN IMMEDIATE takes the write lock first (waiting up to the busy timeout): the schema check
  // and the rows happen under one lock, and a killed run rolls back to nothing.
  db.exec("BEGIN IMMEDIATE", "cannot start a transaction");
  try {
    const int version = db.user_version();
    check_schema(db, version);
    if (version == 0) {
      db.exec(fmt::format("CREATE TABLE runs (id INTEGER PRIMARY KEY, date TEXT NOT NULL, suite TEXT NOT NULL, "
                          "suite_hash TEXT, model TEXT, model_hash TEXT, detector_hash TEXT, version TEXT, filter TEXT, "
                          "pass INTEGER, {});"
                          "CREATE TABLE groups (run_id INTEGER NOT NULL REFERENCES runs(id), kind TEXT NOT NULL, "
                          "name TEXT NOT NULL, {}, pass INTEGER);"
                          "CREATE TABLE gates (run_id INTEGER NOT NULL REFERENCES runs(id), scope TEXT NOT NULL, "
                          "gate TEXT NOT NULL, limit_value REAL, value REAL, pass INTEGER, reason TEXT);"
                          "CREATE INDEX runs_by_suite ON runs(suite, date);"
                          "PRAGMA user_version = {};",
                          kFigureColumns, kFigureColumns, kHistorySchema),
              "cannot create the schema");
    }
    Stmt run(db, fmt::format("INSERT INTO runs (date, suite, suite_hash, model, model_hash, detector_hash, version, filter, "
                             "pass, {}) VALUES ({})",
                             kFigureNames, placeholders(9 + kFigureCount)));
    run.text(id.date).text(report.suite).text(id.suite_hash).text(report.model).text(id.model_hash).text(id.detector_hash);
    run.text(id.version).text(report.filter).integer(report.pass).figures(report.total).step();
    const std::int64_t run_id = sqlite3_last_insert_rowid(db.get());
    const std::string group_sql =
        fmt::format("INSERT INTO groups (run_id, kind, name, {}, pass) VALUES ({})", kFigureNames, placeholders(4 + kFigureCount));
    const auto group = [&](const char* kind, const scenarios::GroupStats& g) {
      Stmt s(db, group_sql);
      s.integer(run_id).text(kind).text(g.name).figures(g).integer(g.pass).step();
    };
    const std::string gate_sql = "INSERT INTO gates (run_id, scope, gate, limit_value, value, pass, reason) VALUES (?, ?, ?, ?, ?, ?, ?)";
    const auto gates = [&](const std::string& scope, const scenarios::GroupStats& g) {
      for (const auto& c : g.gates) {
        Stmt s(db, gate_sql);
        s.integer(run_id).text(scope).text(c.gate).real(c.limit).real(c.value).integer(c.pass).text(c.reason).step();
      }
    };
    for (const auto& g : report.scenarios) group("scenario", g), gates(g.name, g);
    for (const auto& g : report.by_provenance) group("provenance", g);
    gates("suite", report.total);
    db.exec("COMMIT", "cannot commit the run");
    return run_id;
  } catch (...) {
    sqlite3_exec(db.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<HistoryRow> read_history(const fs::path& file, const std::string& suite) {
  const Db db(file, false);
  const int version = db.user_version();
  check_schema(db, version);
  std::vector<HistoryRow> rows;
  if (version == 0) return rows;  // an empty database: nothing recorded yet
  Stmt s(db, "SELECT id, date, suite, suite_hash, model, model_hash, detector_hash, version, filter, pass, views, handles, "
             "tp, fp, fp_views, fp_rate, fp_upper95, recall, recall_lower95, grasp_median_m, grasp_p95_m, side_checked, "
             "side_accuracy FROM runs WHERE ?1 = '' OR suite = ?1 ORDER BY date, id");
  s.text(suite);
  while (s.step()) {
    HistoryRow r;
    int c = 0;
    r.id = s.col_int(c++);
    r.identity.date = s.col_text(c++);
    r.suite = s.col_text(c++);
    r.identity.suite_hash = s.col_text(c++);
    r.model = s.col_text(c++);
    r.identity.model_hash = s.col_text(c++);
    r.identity.detector_hash = s.col_text(c++);
    r.identity.version = s.col_text(c++);
    r.filter = s.col_text(c++);
    r.pass = s.col_int(c++) != 0;
    r.views = static_cast<int>(s.col_int(c++));
    r.handles = static_cast<int>(s.col_int(c++));
    r.tp = static_cast<int>(s.col_int(c++));
    r.fp = static_cast<int>(s.col_int(c++));
    r.fp_views = static_cast<int>(s.col_int(c++));
    r.fp_rate = s.col_real(c++);
    r.fp_upper95 = s.col_real(c++);
    r.recall = s.col_real(c++);
    r.recall_lower95 = s.col_real(c++);
    r.grasp_median_m = s.col_real(c++);
    r.grasp_p95_m = s.col_real(c++);
    r.side_checked = static_cast<int>(s.col_int(c++));
    r.side_accuracy = s.col_real(c++);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string history_table(const std::vector<HistoryRow>& rows) {
  std::string out = fmt::format("{:<20}  {:<12}  {:<22}  {:<16}  {:>9}  {:>8}  {:>14}  {:>8}  {:>15}  {:>6}  {:<4}\n", "date",
                                "suite", "version", "model hash", "FP views", "FP bound", "recall", "recall≥",
                                "grasp med/p95", "side", "pass");
  for (const auto& r : rows) {
    const std::string recall = r.handles ? fmt::format("{:.4f} {}/{}", r.recall, r.tp, r.handles) : "–";
    const std::string lower = r.handles ? fmt::format("{:.4f}", r.recall_lower95) : "–";
    const std::string grasp = r.tp ? fmt::format("{:.1f}/{:.1f} mm", r.grasp_median_m * 1e3, r.grasp_p95_m * 1e3) : "–";
    const std::string side = r.side_checked ? fmt::format("{:.3f}", r.side_accuracy) : "–";
    out += fmt::format("{:<20}  {:<12}  {:<22}  {:<16}  {:>9}  {:>8.4f}  {:>14}  {:>8}  {:>15}  {:>6}  {:<4}\n",
                       r.identity.date, r.suite, r.identity.version.substr(0, 22), r.identity.model_hash.substr(0, 16),
                       fmt::format("{}/{}", r.fp_views, r.views), r.fp_upper95, recall, lower, grasp, side,
                       r.pass ? "pass" : "FAIL");
  }
  return out;
}

}  // namespace doorsim::reports
