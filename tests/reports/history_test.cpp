// The results history on a real SQLite file in a temporary folder: runs recorded and read back,
// a newer schema refused, a locked database refused with nothing written, a non-database refused.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/reports/history.h"
#include "file_bytes.h"
#include <fmt/format.h>
#include "hand_made_run.h"

namespace doorsim::reports {
namespace {
namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("doorsim_history_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

scenarios::SuiteReport report(const std::vector<int>& fp_views, const std::vector<int>& missed, const std::string& suite = "handmade") {
  return scenarios::build_report(testing::hand_made_suite(suite), testing::hand_made_views(fp_views, missed), "default", "");
}

RunIdentity identity(const std::string& date, const std::string& version) {
  return {date, "00000000000000aa", "1234567890abcdef", "defaults", version};
}

// Runs a statement on its own connection; returns the first column of the first row as int.
int query_int(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(h);
  const int v = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int(st, 0) : -1;
  sqlite3_finalize(st);
  sqlite3_close(h);
  return v;
}

void exec(sqlite3* h, const std::string& sql) {
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
}

TEST(History, TwoRunsRecordedAndReadBack) {
  const fs::path d = temp("two_runs");
  const fs::path db = d / "history.sqlite";
  const auto id1 = record_run(db, identity("2024-05-01T10:00:00Z", "v1"), report({}, {}));
  const auto id2 = record_run(db, identity("2024-05-02T10:00:00Z", "v2-dirty"), report({0, 4}, {5}));
  record_run(db, identity("2024-05-03T10:00:00Z", "v2"), report({}, {}, "other"));
  EXPECT_LT(id1, id2);
  EXPECT_EQ(query_int(db, "PRAGMA user_version"), kHistorySchema);
  const auto rows = read_history(db, "handmade");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].identity.version, "v1");
  EXPECT_EQ(rows[0].fp_views, 0);
  EXPECT_EQ(rows[0].views, 12);
  EXPECT_EQ(rows[0].handles, 10);
  EXPECT_EQ(rows[0].tp, 10);
  EXPECT_EQ(rows[1].fp_views, 2);
  EXPECT_EQ(rows[1].tp, 9);
  EXPECT_NEAR(rows[1].recall, 0.9, 1e-12);
  EXPECT_EQ(rows[1].identity.model_hash, "1234567890abcdef");
  EXPECT_EQ(rows[1].identity.detector_hash, "defaults");
  EXPECT_EQ(rows[1].identity.date, "2024-05-02T10:00:00Z");
  EXPECT_EQ(read_history(db).size(), 3u);
  // Per scenario and per provenance rows, and the gates, beside each run.
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM groups WHERE kind = 'scenario'"), 9);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM groups WHERE kind = 'provenance'"), 9);
  EXPECT_EQ(query_int(db, fmt::format("SELECT fp_views FROM groups WHERE run_id = {} AND name = 'door'", id2)), 1);
  const std::string table = history_table(rows);
  EXPECT_NE(table.find("v2-dirty"), std::string::npos) << table;
  EXPECT_NE(table.find("2/12"), std::string::npos) << table;
  EXPECT_NE(table.find("0.9000 9/10"), std::string::npos) << table;
  EXPECT_NE(utc_now_iso8601().find('T'), std::string::npos);
  EXPECT_EQ(utc_now_iso8601().back(), 'Z');
  fs::remove_all(d);
}

TEST(History, NewerSchemaIsRefused) {
  const fs::path d = temp("newer");
  const fs::path db = d / "history.sqlite";
  record_run(db, identity("2024-05-01T10:00:00Z", "v1"), report({}, {}));
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  exec(h, fmt::format("PRAGMA user_version = {}", kHistorySchema + 1));
  sqlite3_close(h);
  for (int writing = 0; writing < 2; ++writing) {
    try {
      if (writing) record_run(db, identity("2024-05-02T10:00:00Z", "v2"), report({}, {}));
      else read_history(db);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(db.string()), std::string::npos) << m;
      EXPECT_NE(m.find("newer schema"), std::string::npos) << m;
    }
  }
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM runs"), 1);  // nothing written
  fs::remove_all(d);
}

TEST(History, LockedDatabaseIsRefusedAndNothingWritten) {
  const fs::path d = temp("locked");
  const fs::path db = d / "history.sqlite";
  record_run(db, identity("2024-05-01T10:00:00Z", "v1"), report({}, {}));
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &other), SQLITE_OK);
  exec(other, "BEGIN EXCLUSIVE");
  try {
    record_run(db, identity("2024-05-02T10:00:00Z", "v2"), report({}, {}));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(db.string()), std::string::npos) << m;
    EXPECT_NE(m.find("locked"), std::string::npos) << m;
    EXPECT_NE(m.find("nothing was written"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_THROW(read_history(db), InputError);  // an exclusive lock keeps readers out too
  exec(other, "ROLLBACK");
  sqlite3_close(other);
  EXPECT_EQ(read_history(db).size(), 1u);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM groups"), 6);  // the first run's 3 + 3 only
  fs::remove_all(d);
}

TEST(History, FileThatIsNotADatabaseIsRefused) {
  const fs::path d = temp("not_db");
  const fs::path file = d / "notes.sqlite";
  std::ofstream(file) << "these are notes, not a database; they are long enough to fill a header page...........\n"
                      << std::string(200, 'x') << "\n";
  const std::string before = testing::file_bytes(file);
  for (int writing = 0; writing < 2; ++writing) {
    try {
      if (writing) record_run(file, identity("2024-05-02T10:00:00Z", "v2"), report({}, {}));
      else read_history(file);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string()), std::string::npos) << m;
      EXPECT_NE(m.find("not a results history"), std::string::npos) << m;
    }
  }
  EXPECT_EQ(testing::file_bytes(file), before);
  EXPECT_THROW(read_history(d / "missing.sqlite"), InputError);
  fs::remove_all(d);
}

// A recorded run survives a crash: every connection that writes syncs each commit (FULL).
TEST(History, WritesAreSynchronousFull) {
  const auto file = fs::temp_directory_path() / "doorsim_history_sync.sqlite";
  fs::remove(file);
  EXPECT_EQ(history_write_synchronous(file), 2);
  fs::remove(file);
}

}  // namespace
}  // namespace doorsim::reports
