// The scenario harness end to end on a tiny suite: real renders, sensor, detector and a small
// real ensemble. Shards merged give the single run's reports byte for byte; the thread count
// changes nothing; an interrupted run resumes.
#include <gtest/gtest.h>

#include "file_bytes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/suite_runner.h"
#include "synthetic_ensemble.h"

namespace doorsim::scenarios {
namespace {

namespace fs = std::filesystem;

const char* kSuite = R"(
suite: tiny
seed: 3
sensor: xtion
defaults:
  approach: {poses: [[0.9, 0.0, 0.0], [1.2, 0.2, 25], [1.0, -0.1, -15]]}
gates: {max_fp_rate: 0.5}
scenarios:
  - scenes: [oak_lever_matte, wall_switches_sign]
  - name: knob_sweep
    scene: office_knob_chrome
    approach: {sweep: {distance_m: [0.8, 1.2, 2], yaw_deg: [-20, 20, 2]}}
)";

std::vector<ViewResult> run_into(const SuiteSpec& s, const ensemble::StackedEnsemble& e, const fs::path& out, int jobs,
                                 int shard, int count) {
  RunOptions o;
  o.jobs = jobs;
  o.shard = shard;
  o.shard_count = count;
  o.model = "synthetic";
  return run_suite(s, e, o, out).views;
}

TEST(SuiteRun, ShardsMergeToTheSingleRunByteForByte) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_suite_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.yaml") << kSuite;
  const SuiteSpec suite = load_suite(dir / "tiny.yaml");
  const ensemble::StackedEnsemble e = testing::synthetic_ensemble();

  const auto single = run_into(suite, e, dir / "single", 2, 0, 1);
  ASSERT_EQ(single.size(), 10u);
  const SuiteReport report = build_report(suite, single, "synthetic", "");
  write_reports(report, suite, single, dir / "single");
  EXPECT_EQ(report.total.views, 10);
  EXPECT_GT(report.total.handles, 0);
  // Every view with a false positive or a miss has a triage folder: the whole frame for a false
  // positive, the overlay and the reproduce command for a miss.
  for (const auto& v : single) {
    const bool worth_a_look = v.fp > 0 || v.misses > 0;
    EXPECT_EQ(!v.triage.empty(), worth_a_look) << v.view;
    if (!worth_a_look) continue;
    EXPECT_TRUE(fs::exists(dir / "single" / v.triage / "overlay.png")) << v.triage;
    EXPECT_TRUE(fs::exists(dir / "single" / v.triage / "reproduce.txt")) << v.triage;
    EXPECT_EQ(fs::exists(dir / "single" / v.triage / "cloud.pcd"), v.fp > 0) << v.triage;
  }

  // Three shards into three folders (as three machines would), then merged.
  for (int i = 0; i < 3; ++i) run_into(suite, e, dir / ("shard" + std::to_string(i)), 1, i, 3);
  std::string filter, model;
  const auto merged = merge_shards(suite, {dir / "shard0", dir / "shard1", dir / "shard2"}, dir / "merged", {}, &filter, &model);
  EXPECT_EQ(model, "synthetic");
  write_reports(build_report(suite, merged, model, filter), suite, merged, dir / "merged");
  for (const char* f : {"report.json", "junit.xml", "summary.md", "views.csv", "heatmap_knob_sweep_recall.png",
                        "heatmap_knob_sweep_fp.png"}) {
    ASSERT_TRUE(fs::exists(dir / "merged" / f)) << f;
    EXPECT_TRUE(testing::file_bytes(dir / "single" / f) == testing::file_bytes(dir / "merged" / f)) << f;
  }
  // A missing shard, a shard of another suite: input errors naming the file.
  EXPECT_THROW(merge_shards(suite, {dir / "shard0", dir / "shard2"}, dir / "bad", {}, nullptr, nullptr), InputError);
  std::ofstream(dir / "other.yaml") << kSuite << "# changed\n";
  EXPECT_THROW(merge_shards(load_suite(dir / "other.yaml"), {dir / "shard0", dir / "shard1", dir / "shard2"}, dir / "bad",
                            {}, nullptr, nullptr),
               InputError);

  // One thread gives the same views as two; a rerun resumes from the records and agrees.
  const auto one = run_into(suite, e, dir / "one_thread", 1, 0, 1);
  ASSERT_EQ(one.size(), single.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].to_json().dump(), single[i].to_json().dump()) << i;
  fs::remove(dir / "one_thread" / "shard-0-of-1.jsonl");
  for (int v : {1, 4, 7}) fs::remove(dir / "one_thread" / ".views" / (std::string(6 - std::to_string(v).size() + 1, '0') + std::to_string(v) + ".json"));
  RunOptions o;
  o.model = "synthetic";
  const ShardOutput resumed = run_suite(suite, e, o, dir / "one_thread");
  EXPECT_EQ(resumed.resumed, 7);
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(resumed.views[i].to_json().dump(), one[i].to_json().dump()) << i;
  // Records of another program or model file are not reused.
  o.fingerprint = "another build";
  const ShardOutput rebuilt = run_suite(suite, e, o, dir / "one_thread");
  EXPECT_EQ(rebuilt.resumed, 0);
  EXPECT_EQ(rebuilt.redone, static_cast<int>(one.size()));
  EXPECT_EQ(run_suite(suite, e, o, dir / "one_thread").resumed, static_cast<int>(one.size()));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace doorsim::scenarios
