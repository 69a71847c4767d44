// The scenario harness without rendering: suite files, Clopper–Pearson, view scoring on hand-made
// detections and truth, gates at their boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "hand_made_decision.h"
#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/rate_stats.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenarios/suite_report.h"
#include "doorsim/scenarios/view_result.h"

namespace doorsim::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(ClopperPearson, ReferenceValues) {
  // 0 of n: 1 − 0.05^(1/n) exactly; 0 in 40 views does not pass a 1% limit.
  EXPECT_NEAR(clopper_pearson_upper(0, 40), 0.0722, 1e-4);
  EXPECT_GT(clopper_pearson_upper(0, 40), 0.01);
  EXPECT_EQ(views_needed_for_zero(0.01), 299);
  EXPECT_LE(clopper_pearson_upper(0, 299), 0.01);
  EXPECT_GT(clopper_pearson_upper(0, 298), 0.01);
  EXPECT_NEAR(clopper_pearson_upper(0, 3870), 7.74e-4, 1e-6);
  // Published one-sided 95% bounds (e.g. Clopper & Pearson 1934 tables; R binom.test).
  EXPECT_NEAR(clopper_pearson_upper(1, 100), 0.0466, 1e-4);
  EXPECT_NEAR(clopper_pearson_lower(45, 50), 0.8011, 1e-3);
  // The defining property, against a directly summed binomial CDF.
  for (int k : {1, 3, 10}) {
    const int n = 60;
    const double p = clopper_pearson_upper(k, n);
    double cdf = 0, term = std::pow(1 - p, n);
    for (int i = 0; i <= k; ++i) {
      cdf += term;
      term *= (n - i) / (i + 1.0) * p / (1 - p);
    }
    EXPECT_NEAR(cdf, 0.05, 1e-9) << k;
  }
  EXPECT_EQ(clopper_pearson_upper(7, 7), 1.0);
  EXPECT_EQ(clopper_pearson_lower(0, 7), 0.0);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& text) {
  try {
    load_suite(write("doorsim_bad_suite.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, LoadsSweepsPosesDefaultsAndExpandsDeterministically) {
  const SuiteSpec s = load_suite(write("doorsim_suite.yaml", R"(
suite: t
seed: 5
defaults: {approach: {poses: [[1.0, 0.0, 0.0], [1.2, 0.1, 10]]}, repeats: 2, gates: {max_fp_rate: 0.2}}
gates: {min_recall: 0.5}
scenarios:
  - scenes: [oak_lever_matte, wall_plain]
  - name: sweep
    scene: office_knob_chrome
    approach: {sweep: {distance_m: [0.8, 1.2, 3], yaw_deg: [-20, 20, 2]}}
    head: [10, -5]
    repeats: 1
    gates: {max_grasp_error_m: {p95: 0.05}}
)"));
  ASSERT_EQ(s.scenarios.size(), 3u);
  EXPECT_EQ(s.scenarios[0].name, "oak_lever_matte");
  EXPECT_EQ(s.scenarios[0].poses.size(), 2u);
  EXPECT_EQ(s.scenarios[0].repeats, 2);
  EXPECT_DOUBLE_EQ(*s.scenarios[1].gates.max_fp_rate, 0.2);
  EXPECT_EQ(s.scenarios[2].poses.size(), 6u);
  EXPECT_DOUBLE_EQ(s.scenarios[2].poses[2].distance_m, 1.0);
  EXPECT_EQ(s.scenarios[2].head.aim, sim::HeadAim::kJoints);
  // A scenario's gates add to (and override) the defaults'.
  EXPECT_DOUBLE_EQ(*s.scenarios[2].gates.max_fp_rate, 0.2);
  EXPECT_DOUBLE_EQ(*s.scenarios[2].gates.max_grasp_p95_m, 0.05);
  EXPECT_FALSE(s.scenarios[2].gates.min_recall);
  const auto views = expand_views(s);
  EXPECT_EQ(views.size(), 2u * 2 + 2 * 2 + 6);
  EXPECT_EQ(expand_views(s)[7].sensor_seed, views[7].sensor_seed);
  EXPECT_NE(views[0].sensor_seed, views[1].sensor_seed);
  // Shards partition the views.
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) total += shard_views(views, i, 3).size();
  EXPECT_EQ(total, views.size());
  EXPECT_TRUE(name_matches("oak_lever_matte", "oak_*"));
  EXPECT_TRUE(name_matches("oak_lever_matte", "*lever*"));
  EXPECT_FALSE(name_matches("wall_plain", "oak_*"));
  EXPECT_TRUE(name_matches("wall_plain", "wall_pl?in"));
}

TEST(Suite, BadSuitesNameTheFileAndKey) {
  EXPECT_NE(error_of("scenarios: [{scene: no_such_scene}]\n").find("scenarios[0].scene"), std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: no_such_scene}]\n").find("doorsim_bad_suite.yaml"), std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, approach: {sweep: {distance_m: [1.5, 0.7, 3]}}}]\n")
                .find("distance_m[1]"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, approach: {sweep: {distance_m: [0.7, 1.5, 0]}}}]\n")
                .find("distance_m[2]"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, approach: {sweep: {distance_m: [0.1, 1.5, 3]}}}]\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, gates: {max_false_positives: 1}}]\n").find("max_false_positives"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, gates: {min_recall: 1.5}}]\n").find("gates.min_recall"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, head: sideways}]\n").find("head"), std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain}, {scene: wall_plain}]\n").find("two scenarios"), std::string::npos);
  EXPECT_NE(error_of("scenarios: []\n").find("scenarios"), std::string::npos);
  EXPECT_NE(error_of("scenarios: [{scene: wall_plain, spec: {}}]\n").find("exactly one"), std::string::npos);
  EXPECT_NE(error_of("seeds: 3\nscenarios: [{scene: wall_plain}]\n").find("seeds"), std::string::npos);
  EXPECT_NE(error_of("detector: no_such_params.yaml\nscenarios: [{scene: wall_plain}]\n").find("detector"), std::string::npos);
  write("doorsim_bad_params.yaml", "knob_max_width_m: -3\n");
  EXPECT_NE(error_of("detector: doorsim_bad_params.yaml\nscenarios: [{scene: wall_plain}]\n").find("knob_max_width_m"),
            std::string::npos);
}

TEST(Suite, NamesItsDetectorParametersAndTheyChangeItsHash) {
  write("doorsim_params_a.yaml", "geometry_gate: false\n");
  write("doorsim_params_b.yaml", "geometry_gate: true\n");
  const SuiteSpec plain = load_suite(write("doorsim_suite_p0.yaml", "scenarios: [{scene: wall_plain}]\n"));
  EXPECT_TRUE(plain.detector.geometry_gate);
  EXPECT_TRUE(plain.detector_file.empty());
  const SuiteSpec a = load_suite(write("doorsim_suite_p1.yaml", "detector: doorsim_params_a.yaml\nscenarios: [{scene: wall_plain}]\n"));
  EXPECT_FALSE(a.detector.geometry_gate);
  write("doorsim_params_a.yaml", "geometry_gate: true\n");
  const SuiteSpec b = load_suite(write("doorsim_suite_p1.yaml", "detector: doorsim_params_a.yaml\nscenarios: [{scene: wall_plain}]\n"));
  EXPECT_TRUE(b.detector.geometry_gate);
  EXPECT_NE(a.hash, b.hash);  // resumed records of other parameters are not reused
}

// A frame by hand: the camera at the origin of W looking along +x (optical z = W x), two handles
// in front of it, a distractor's pixels labelled.
sim::Frame hand_made_frame() {
  sim::Frame f;
  auto truth = std::make_shared<scenes::SceneTruth>();
  scenes::HandleTruth lever;
  lever.name = "f0_lever";
  lever.type = 2;
  lever.side = scenes::Side::kRight;
  lever.p_WG = {1.0, 0.0, 0.0};
  scenes::HandleTruth knob = lever;
  knob.name = "f1_knob";
  knob.type = 1;
  knob.side = scenes::Side::kLeft;
  knob.p_WG = {1.0, 0.3, 0.0};
  truth->handles = {lever, knob};
  f.truth = truth;
  f.intrinsics = robot_model::CameraIntrinsics::xtion();
  Eigen::Matrix3d R;  // columns: optical x, y, z in W
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  f.X_WC.linear() = R;
  f.X_WB = Eigen::Isometry3d::Identity();
  f.labels = cv::Mat(480, 640, CV_8UC1, cv::Scalar(static_cast<int>(scenes::SemanticClass::kDoor)));
  for (const auto& h : truth->handles) {
    const auto uv = *f.intrinsics.project(f.X_WC.inverse() * h.p_WG);
    cv::circle(f.labels, {static_cast<int>(uv.x()), static_cast<int>(uv.y())}, 6,
               cv::Scalar(static_cast<int>(h.type == 1 ? scenes::SemanticClass::kKnob : scenes::SemanticClass::kLever)),
               cv::FILLED);
  }
  cv::rectangle(f.labels, {600, 10, 20, 20}, cv::Scalar(static_cast<int>(scenes::SemanticClass::kLightSwitch)), cv::FILLED);
  return f;
}

perception::Candidate candidate(Eigen::Vector3d p_BG, perception::HandleSide side, cv::Rect box = {}) {
  perception::Candidate c;
  c.p_BG = p_BG;
  c.side = side;
  c.pixel_box = box;
  return c;
}

using doorsim::testing::decision;

TEST(Scoring, HandMadeDetections) {
  const sim::Frame f = hand_made_frame();
  perception::Detection det;
  det.candidates = {candidate({1.0, 0.01, 0.0}, perception::HandleSide::kRight),   // on the lever, 1 cm off
                    candidate({1.0, 0.3, 0.03}, perception::HandleSide::kLeft),    // on the knob, but called a lever
                    candidate({1.0, -0.5, 0.0}, perception::HandleSide::kLeft, {600, 10, 20, 20}),  // the switch
                    candidate({1.0, 0.0, 0.02}, perception::HandleSide::kRight),   // the lever again, unsure
                    candidate({1.0, 0.6, 0.0}, perception::HandleSide::kLeft)};    // Type 0: not a handle claim
  const std::vector<ensemble::Decision> d = {decision(2, true), decision(2, true), decision(1, true), decision(2, false),
                                             decision(0, true)};
  const ViewResult r = score_view(det, d, f);
  EXPECT_EQ(r.handles_in_view, 2);
  EXPECT_EQ(r.candidates, 5);
  EXPECT_EQ(r.accepted, 3);
  EXPECT_EQ(r.tp, 1);
  EXPECT_EQ(r.wrong_type, 1);
  EXPECT_EQ(r.fp, 1);
  ASSERT_EQ(r.fp_hits.size(), 1u);
  EXPECT_EQ(r.fp_hits[0], "light_switch");
  EXPECT_EQ(r.fp_candidates[0], 2);
  EXPECT_EQ(r.misses, 1);  // the knob: only a wrong-type detection sat on it
  EXPECT_EQ(r.unsure, 1);
  ASSERT_EQ(r.grasp_errors_m.size(), 1u);
  EXPECT_NEAR(r.grasp_errors_m[0], 0.01, 1e-9);
  EXPECT_EQ(r.side_checked, 1);
  EXPECT_EQ(r.side_correct, 1);
  // A detection 6 cm from the lever is not on it: a false positive that hit the door.
  perception::Detection off;
  off.candidates = {candidate({1.0, 0.06, 0.0}, perception::HandleSide::kRight)};
  const ViewResult r2 = score_view(off, {decision(2, true)}, f);
  EXPECT_EQ(r2.fp, 1);
  EXPECT_EQ(r2.tp, 0);
  EXPECT_EQ(r2.misses, 2);
  EXPECT_EQ(r.miss_causes, std::vector<std::string>{"wrong type"});
  EXPECT_EQ(r2.miss_causes, (std::vector<std::string>{"not detected", "not detected"}));
  // Why a handle was missed: the cause nearest to a find among the candidates on it.
  perception::Detection both;
  both.candidates = {candidate({1.0, 0.01, 0.0}, perception::HandleSide::kRight),  // the lever
                     candidate({1.0, 0.0, 0.0}, perception::HandleSide::kRight),   // the lever again
                     candidate({1.0, 0.3, 0.03}, perception::HandleSide::kLeft)};  // the knob
  ensemble::Decision vetoed = decision(2, false);
  vetoed.veto = "lever/bar: too small";
  EXPECT_EQ(score_view(both, {decision(0, true), decision(2, false), decision(0, true)}, f).miss_causes,
            (std::vector<std::string>{"below margin", "type 0"}));
  EXPECT_EQ(score_view(both, {vetoed, decision(2, false), decision(1, false)}, f).miss_causes,
            (std::vector<std::string>{"geometry", "below margin"}));
  // Round trip through the per-view record.
  const ViewResult back = ViewResult::from_json(r.to_json());
  EXPECT_EQ(back.to_json().dump(), r.to_json().dump());
}

TEST(Gates, AtTheirBoundaries) {
  SuiteSpec s;
  s.name = "g";
  ScenarioSpec sc;
  sc.name = "a";
  sc.gates.min_recall = 0.9;
  sc.gates.max_fp_rate = clopper_pearson_upper(0, 10);  // exactly what 0 in 10 gives
  sc.gates.max_grasp_median_m = 0.02;
  sc.gates.max_wrong_type_rate = 0.1;
  sc.gates.min_side_accuracy = 0.9;
  s.scenarios = {sc};
  std::vector<ViewResult> views(10);
  for (int i = 0; i < 10; ++i) {
    views[i].view = i;
    views[i].scenario = "a";
    views[i].handles_in_view = 1;
    views[i].tp = i < 9 ? 1 : 0;  // recall exactly 0.9
    views[i].misses = 1 - views[i].tp;
    if (views[i].tp) {
      views[i].grasp_errors_m = {0.02};  // median exactly 0.02
      views[i].side_checked = 1;
      views[i].side_correct = 1;
    }
  }
  views[0].wrong_type = 1;  // 1 of 10 detections on a handle: exactly 0.1
  views[0].tp = 0, views[0].misses = 1, views[0].grasp_errors_m.clear(), views[0].side_checked = 0, views[0].side_correct = 0;
  views[9].tp = 1, views[9].misses = 0, views[9].grasp_errors_m = {0.02}, views[9].side_checked = 1, views[9].side_correct = 1;
  SuiteReport r = build_report(s, views, "m", "");
  ASSERT_EQ(r.scenarios.size(), 1u);
  for (const auto& g : r.scenarios[0].gates) EXPECT_TRUE(g.pass) << g.gate << ": " << g.reason;
  EXPECT_TRUE(r.pass);
  // One step past each boundary fails it.
  views[1].fp = 1;
  views[1].fp_hits = {"frame"};
  views[1].fp_candidates = {0};
  views[2].tp = 0, views[2].misses = 1, views[2].grasp_errors_m.clear(), views[2].side_checked = 0, views[2].side_correct = 0;
  r = build_report(s, views, "m", "");
  EXPECT_FALSE(r.pass);
  int failed = 0;
  for (const auto& g : r.scenarios[0].gates) failed += !g.pass;
  EXPECT_EQ(failed, 3);  // the FP rate, recall and wrong-type rate (1 of 9)
  EXPECT_EQ(r.scenarios[0].fp_by_hit.at("frame"), 1);
  // The FP gate with no false positive but too few views says how many would do.
  s.scenarios[0].gates = {};
  s.scenarios[0].gates.max_fp_rate = 0.01;
  views[1].fp = 0, views[1].fp_hits.clear(), views[1].fp_candidates.clear();
  r = build_report(s, views, "m", "");
  ASSERT_EQ(r.scenarios[0].gates.size(), 1u);
  EXPECT_FALSE(r.scenarios[0].gates[0].pass);
  EXPECT_NE(r.scenarios[0].gates[0].reason.find("299"), std::string::npos) << r.scenarios[0].gates[0].reason;
}

}  // namespace
}  // namespace doorsim::scenarios
