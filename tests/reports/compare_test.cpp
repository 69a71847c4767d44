// The comparison of two runs on hand-made view records: each kind of change, McNemar's exact
// p-values against hand-computed ones, run folders read back, and bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/reports/compare.h"
#include "doorsim/reports/compare_writer.h"
#include "doorsim/reports/mcnemar.h"
#include "doorsim/reports/run_folder.h"
#include "file_bytes.h"
#include "hand_made_run.h"

namespace doorsim::reports {
namespace {
namespace fs = std::filesystem;
using testing::view;

std::vector<scenarios::ViewResult> one(const scenarios::ViewResult& v) { return {v}; }

TEST(McNemar, ExactPValuesMatchHandComputedOnes) {
  // Two-sided exact: 2 · P(X ≤ min(b, c)), X ~ Binomial(b + c, 1/2).
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 0.021484375, 1e-9);  // 2 · 11/1024
  EXPECT_NEAR(mcnemar_exact_p(9, 1), 0.021484375, 1e-9);  // symmetric
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 0.0625, 1e-9);       // 2 / 32
  EXPECT_NEAR(mcnemar_exact_p(2, 10), 0.038574219, 1e-8);  // 2 · 79/4096
  EXPECT_NEAR(mcnemar_exact_p(0, 6), 0.03125, 1e-9);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(4, 4), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(3, 4), 1.0);  // capped at 1
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  // A large, even split: far from significant; a lopsided one: very significant.
  EXPECT_GT(mcnemar_exact_p(500, 520), 0.5);
  EXPECT_LT(mcnemar_exact_p(10, 60), 1e-8);
}

TEST(Compare, GainedFalsePositiveIsWorseAndFailsTheDefaultLimit) {
  const auto c = compare_views(one(view(0, "door", 0, {{"h", true}})), one(view(0, "door", 1, {{"h", true}})), {}, {});
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_TRUE(c.changes[0].gained_fp());
  EXPECT_TRUE(c.changes[0].worse());
  EXPECT_FALSE(c.changes[0].better());
  EXPECT_EQ(c.total.gained_fp, 1);
  EXPECT_EQ(c.total.lost_fp, 0);
  EXPECT_EQ(c.total.fp_test.c, 1);
  EXPECT_TRUE(c.fp_fail);
  EXPECT_FALSE(c.pass());
  CompareOptions lenient;
  lenient.max_new_fp_views = 1;
  EXPECT_TRUE(compare_views(one(view(0, "door", 0, {})), one(view(0, "door", 1, {})), {}, lenient).pass());
}

TEST(Compare, LostFalsePositiveIsBetter) {
  const auto c = compare_views(one(view(0, "door", 2, {})), one(view(0, "door", 0, {})), {}, {});
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_TRUE(c.changes[0].lost_fp());
  EXPECT_TRUE(c.changes[0].better());
  EXPECT_FALSE(c.changes[0].worse());
  EXPECT_EQ(c.total.lost_fp, 1);
  EXPECT_EQ(c.total.base_fp_views, 1);
  EXPECT_EQ(c.total.new_fp_views, 0);
  EXPECT_TRUE(c.pass());
}

TEST(Compare, NewlyMissedAndNewlyFoundHandles) {
  // View 0: a found, b found → a missed; view 1: c missed → found.
  const std::vector<scenarios::ViewResult> base = {view(0, "door", 0, {{"a", true}, {"b", true}}), view(1, "door", 0, {{"c", false}})};
  const std::vector<scenarios::ViewResult> now = {view(0, "door", 0, {{"a", false}, {"b", true}}), view(1, "door", 0, {{"c", true}})};
  const auto c = compare_views(base, now, {}, {});
  ASSERT_EQ(c.changes.size(), 2u);
  ASSERT_EQ(c.changes[0].newly_missed.size(), 1u);
  EXPECT_EQ(c.changes[0].newly_missed[0].name, "a");
  EXPECT_EQ(c.changes[0].newly_missed[0].miss_cause, "type 0");
  EXPECT_TRUE(c.changes[0].worse());
  ASSERT_EQ(c.changes[1].newly_found.size(), 1u);
  EXPECT_EQ(c.changes[1].newly_found[0].name, "c");
  EXPECT_TRUE(c.changes[1].better());
  EXPECT_EQ(c.total.handles, 3);
  EXPECT_EQ(c.total.base_found, 2);
  EXPECT_EQ(c.total.new_found, 2);
  EXPECT_EQ(c.total.recall_test.b, 1);
  EXPECT_EQ(c.total.recall_test.c, 1);
  EXPECT_DOUBLE_EQ(c.total.recall_test.p, 1.0);
  EXPECT_FALSE(c.recall_fail);
}

TEST(Compare, SignificantRecallDropFails) {
  std::vector<scenarios::ViewResult> base, now;
  for (int i = 0; i < 10; ++i) {
    base.push_back(view(i, "door", 0, {{"h", true}}));
    now.push_back(view(i, "door", 0, {{"h", i >= 6}}));  // six newly missed: p = 0.03125
  }
  const auto c = compare_views(base, now, {}, {});
  EXPECT_EQ(c.total.newly_missed, 6);
  EXPECT_NEAR(c.total.recall_test.p, 0.03125, 1e-9);
  EXPECT_TRUE(c.recall_fail);
  EXPECT_FALSE(c.fp_fail);
  CompareOptions strict;
  strict.alpha = 0.01;  // not significant at 1%
  EXPECT_TRUE(compare_views(base, now, {}, strict).pass());
  // Five newly missed: p = 0.0625, not significant at 5%.
  now[5] = view(5, "door", 0, {{"h", true}});
  EXPECT_FALSE(compare_views(base, now, {}, {}).recall_fail);
}

TEST(Compare, WrongTypeAndGraspErrorChanges) {
  auto b = view(0, "door", 0, {{"h", true}}, 0.004);
  auto n = view(0, "door", 0, {{"h", true}}, 0.020);
  n.wrong_type = 1;
  const auto c = compare_views(one(b), one(n), {}, {});
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].new_wrong_type, 1);
  ASSERT_EQ(c.changes[0].grasp_changes.size(), 1u);
  EXPECT_NEAR(c.changes[0].grasp_changes[0].new_m, 0.020, 1e-12);
  EXPECT_TRUE(c.changes[0].worse());
  EXPECT_EQ(c.total.grasp_worse, 1);
  // Within the threshold: no change at all.
  const auto small = compare_views(one(b), one(view(0, "door", 0, {{"h", true}}, 0.010)), {}, {});
  EXPECT_TRUE(small.changes.empty());
  CompareOptions fine;
  fine.grasp_threshold_m = 0.001;
  EXPECT_EQ(compare_views(one(b), one(view(0, "door", 0, {{"h", true}}, 0.010)), {}, fine).changes.size(), 1u);
}

TEST(Compare, TotalsPerScenarioAndProvenance) {
  const auto base = testing::hand_made_views({}, {});
  const auto now = testing::hand_made_views({0, 11}, {5});
  const std::map<std::string, std::string> prov = {{"door", "test"}, {"sweep", "val"}, {"wall", "unseen"}};
  const auto c = compare_views(base, now, prov, {});
  ASSERT_EQ(c.by_scenario.size(), 3u);
  EXPECT_EQ(c.by_scenario[0].name, "door");
  EXPECT_EQ(c.by_scenario[0].gained_fp, 1);
  EXPECT_EQ(c.by_scenario[1].newly_missed, 1);
  EXPECT_EQ(c.by_scenario[2].gained_fp, 1);
  EXPECT_EQ(c.by_scenario[2].handles, 0);
  ASSERT_EQ(c.by_provenance.size(), 3u);
  EXPECT_EQ(c.by_provenance[0].name, "val");  // train, val, test, unseen order
  EXPECT_EQ(c.by_provenance[1].name, "test");
  EXPECT_EQ(c.by_provenance[2].name, "unseen");
  EXPECT_EQ(c.total.worse_views, 3);
  EXPECT_EQ(c.total.gained_fp, 2);
}

TEST(Compare, ViewsThatDoNotLineUpAreAnInputError) {
  const auto b = view(0, "door", 0, {});
  auto seed = b;
  seed.sensor_seed += 1;
  auto scenario = b;
  scenario.scenario = "wall";
  auto pose = b;
  pose.pose = 7;
  for (const auto& n : {seed, scenario, pose}) {
    try {
      compare_views(one(b), one(n), {}, {}, "base.jsonl", "new.jsonl");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("new.jsonl"), std::string::npos) << m;
      EXPECT_NE(m.find("view 0."), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  EXPECT_THROW(compare_views({b, view(1, "door", 0, {})}, one(b), {}, {}), InputError);
}

fs::path temp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("doorsim_reports_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CompareRuns, RunFoldersComparedWithTriageOfWorseViews) {
  const fs::path d = temp("compare_runs");
  const auto suite = testing::hand_made_suite();
  testing::write_hand_made_run(d / "base", suite, testing::hand_made_views({2}, {}), {40, 160, 40});
  testing::write_hand_made_run(d / "new", suite, testing::hand_made_views({0, 2}, {5}));
  const RunFolder base = load_run_folder(d / "base"), now = load_run_folder(d / "new");
  EXPECT_EQ(now.views.size(), 12u);
  EXPECT_EQ(now.provenance_of("sweep"), "val");
  EXPECT_EQ(now.suite_hash, suite.hash);
  const Comparison c = compare_runs(base, now, {});
  EXPECT_EQ(c.total.gained_fp, 1);
  EXPECT_EQ(c.total.newly_missed, 1);
  EXPECT_FALSE(c.pass());
  write_comparison(c, base, now, d / "cmp");
  for (const char* f : {"compare.md", "compare.json", "report.html"}) EXPECT_TRUE(fs::exists(d / "cmp" / f)) << f;
  const auto j = nlohmann::json::parse(testing::file_bytes(d / "cmp" / "compare.json"));
  EXPECT_EQ(j["total"]["fp_views"]["gained"], 1);
  EXPECT_EQ(j["format"], "doorsim.compare/1");
  // View 0 gained a false positive: NEW's triage copied; BASE had none there.
  EXPECT_TRUE(fs::exists(d / "cmp/triage/door_v000000/overlay.png"));
  EXPECT_TRUE(fs::exists(d / "cmp/triage/door_v000000/views.json"));
  EXPECT_FALSE(fs::exists(d / "cmp/triage/door_v000000/base_overlay.png"));
  // View 5 newly missed its handle: NEW's triage (a miss) and no BASE overlay.
  EXPECT_TRUE(fs::exists(d / "cmp/triage/sweep_v000005/overlay.png"));
  // View 2 had a false positive in both: unchanged, no folder.
  EXPECT_FALSE(fs::exists(d / "cmp/triage/door_v000002"));
  const std::string md = testing::file_bytes(d / "cmp" / "compare.md");
  EXPECT_NE(md.find("**FAIL**"), std::string::npos) << md;
  EXPECT_NE(md.find("gained a false positive"), std::string::npos) << md;

  // NEW lost view 2's false positive relative to a BASE that had it: BASE's overlay beside NEW's.
  testing::write_hand_made_run(d / "new2", suite, testing::hand_made_views({}, {2}));
  const RunFolder now2 = load_run_folder(d / "new2");
  const Comparison c2 = compare_runs(base, now2, {});
  write_comparison(c2, base, now2, d / "cmp2");
  EXPECT_TRUE(fs::exists(d / "cmp2/triage/door_v000002/base_overlay.png"));  // lost FP but newly missed: worse
  EXPECT_TRUE(fs::exists(d / "cmp2/triage/door_v000002/overlay.png"));
  fs::remove_all(d);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CompareRuns, BadRunFoldersAreOneLineErrorsNamingTheFile) {
  const fs::path d = temp("compare_bad");
  const auto suite = testing::hand_made_suite();
  testing::write_hand_made_run(d / "ok", suite, testing::hand_made_views({}, {}));
  // Missing report.json.
  fs::create_directories(d / "empty");
  std::string e = error_of([&] { load_run_folder(d / "empty"); });
  EXPECT_NE(e.find("report.json"), std::string::npos) << e;
  // Truncated report.json.
  fs::copy(d / "ok", d / "truncated", fs::copy_options::recursive);
  const std::string text = testing::file_bytes(d / "ok" / "report.json");
  std::ofstream(d / "truncated" / "report.json", std::ios::trunc) << text.substr(0, text.size() / 2);
  e = error_of([&] { load_run_folder(d / "truncated"); });
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("report.json"), std::string::npos) << e;
  // Another format version.
  fs::copy(d / "ok", d / "v2", fs::copy_options::recursive);
  auto j = nlohmann::json::parse(text);
  j["format"] = "doorsim.report/2";
  std::ofstream(d / "v2" / "report.json", std::ios::trunc) << j.dump();
  e = error_of([&] { load_run_folder(d / "v2"); });
  EXPECT_NE(e.find("format"), std::string::npos) << e;
  EXPECT_NE(e.find("doorsim.report/2"), std::string::npos) << e;
  // A truncated shard file.
  fs::copy(d / "ok", d / "short", fs::copy_options::recursive);
  const std::string shard = testing::file_bytes(d / "ok" / "shard-0-of-1.jsonl");
  std::ofstream(d / "short" / "shard-0-of-1.jsonl", std::ios::trunc) << shard.substr(0, shard.rfind('\n', shard.size() - 2) + 1);
  e = error_of([&] { load_run_folder(d / "short"); });
  EXPECT_NE(e.find("shard-0-of-1.jsonl"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  // Another suite.
  testing::write_hand_made_run(d / "other", testing::hand_made_suite("other"), testing::hand_made_views({}, {}));
  e = error_of([&] { compare_runs(load_run_folder(d / "ok"), load_run_folder(d / "other"), {}); });
  EXPECT_NE(e.find("suite"), std::string::npos) << e;
  EXPECT_NE(e.find("other"), std::string::npos) << e;
  // The same suite with other views (a filter): the views do not line up.
  auto fewer = testing::hand_made_views({}, {});
  fewer.pop_back();
  testing::write_hand_made_run(d / "fewer", suite, fewer);
  e = error_of([&] { compare_runs(load_run_folder(d / "ok"), load_run_folder(d / "fewer"), {}); });
  EXPECT_NE(e.find("do not line up"), std::string::npos) << e;
  fs::remove_all(d);
}

}  // namespace
}  // namespace doorsim::reports
