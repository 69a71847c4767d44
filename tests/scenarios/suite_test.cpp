// The scenario harness without rendering: suite files, view scoring on hand-made
// detections and truth, gates at their boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <opencv2/imgproc.hpp>

#include "hand_made_decision.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/rate_stats.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenarios/suite_report.h"
#include "doorsim/scenarios/view_perturbation.h"
#include "doorsim/scenarios/view_result.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenarios {
namespace {

namespace fs = std::filesystem;
using core::clopper_pearson_lower;
using core::clopper_pearson_upper;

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
  EXPECT_EQ(s.scenarios[2].head.mode, HeadSpec::Mode::kJoints);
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
  lever.kind = "lever";
  lever.material = scenes::Material::kChrome;
  lever.type = 2;
  lever.side = scenes::Side::kRight;
  lever.p_WG = {1.0, 0.0, 0.0};
  scenes::HandleTruth knob = lever;
  knob.name = "f1_knob";
  knob.kind = "knob";
  knob.material = scenes::Material::kMatte;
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
  const ViewResult rv = score_view(both, {vetoed, decision(2, false), decision(1, false)}, f);
  EXPECT_EQ(rv.miss_causes, (std::vector<std::string>{"geometry", "below margin"}));
  // With the reason of the candidate nearest to a find: the check's words, or the answer's margin.
  ASSERT_EQ(rv.handles.size(), 2u);
  EXPECT_EQ(rv.handles[0].miss_detail, "lever/bar: too small");
  EXPECT_EQ(rv.handles[1].miss_detail.rfind("type 1 margin ", 0), 0u) << rv.handles[1].miss_detail;
  EXPECT_EQ(ViewResult::from_json(rv.to_json()).handles[0].miss_detail, "lever/bar: too small");
  // Out of envelope: never accepted, neither an answer nor a false positive, but counted; a handle
  // whose only candidate was judged out of envelope is missed for that reason.
  ensemble::Decision far = decision(2, true);
  far.accepted = false;
  far.out_of_envelope = "3.40 m from the camera > max_range_m 2.50 m";
  perception::Detection one_far;
  one_far.candidates = {candidate({1.0, 0.01, 0.0}, perception::HandleSide::kRight),
                        candidate({1.0, -0.5, 0.0}, perception::HandleSide::kLeft, {600, 10, 20, 20})};
  const ViewResult rf = score_view(one_far, {far, far}, f);
  EXPECT_EQ(rf.out_of_envelope, 2);
  EXPECT_EQ(rf.fp, 0);
  EXPECT_EQ(rf.accepted, 0);
  EXPECT_EQ(rf.unsure, 0);
  EXPECT_EQ(rf.miss_causes, (std::vector<std::string>{"out of envelope", "not detected"}));
  EXPECT_EQ(rf.handles[0].miss_detail, far.out_of_envelope);
  EXPECT_EQ(rf.handles[1].miss_detail, "");
  EXPECT_EQ(ViewResult::from_json(rf.to_json()).out_of_envelope, 2);
  // A record from before the envelope (no such keys) reads as none, so old runs still compare.
  nlohmann::json pre_envelope = rf.to_json();
  pre_envelope.erase("out_of_envelope");
  pre_envelope.erase("handles_beyond_envelope");
  EXPECT_EQ(ViewResult::from_json(pre_envelope).out_of_envelope, 0);
  // With the detector's envelope, the hand-made frame's handles (on the floor, z = 0) are beyond
  // it: not in view for recall, but counted.
  const perception::DetectorParams params;
  const ViewResult rb = score_view(one_far, {far, far}, f, &params);
  EXPECT_EQ(rb.handles_in_view, 0);
  EXPECT_EQ(rb.handles_beyond_envelope, 2);
  EXPECT_EQ(rb.misses, 0);
  // Per handle in view: kind, finish, found, cause.
  ASSERT_EQ(r.handles.size(), 2u);
  EXPECT_EQ(r.handles[0].name, "f0_lever");
  EXPECT_EQ(r.handles[0].kind, "lever");
  EXPECT_EQ(r.handles[0].finish, "chrome");
  EXPECT_TRUE(r.handles[0].found);
  EXPECT_EQ(r.handles[0].miss_cause, "");
  EXPECT_EQ(r.handles[1].kind, "knob");
  EXPECT_EQ(r.handles[1].finish, "matte");
  EXPECT_FALSE(r.handles[1].found);
  EXPECT_EQ(r.handles[1].miss_cause, "wrong type");
  // Round trip through the per-view record, the handles included.
  const ViewResult back = ViewResult::from_json(r.to_json());
  EXPECT_EQ(back.to_json().dump(), r.to_json().dump());
  ASSERT_EQ(back.handles.size(), 2u);
  EXPECT_EQ(back.handles[1].miss_cause, "wrong type");
  // Strict: a record missing a key, or a handle missing one, is an error (the runner redoes it).
  nlohmann::json old_record = r.to_json();
  old_record.erase("handles");
  EXPECT_ANY_THROW(ViewResult::from_json(old_record));
  nlohmann::json damaged = r.to_json();
  damaged["handles"][0].erase("finish");
  EXPECT_ANY_THROW(ViewResult::from_json(damaged));
  damaged = r.to_json();
  damaged["handles"] = 3;
  EXPECT_ANY_THROW(ViewResult::from_json(damaged));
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


TEST(Suite, HeadDefaultsToTheDoorPriorAndReadsItsErrors) {
  const SuiteSpec s = load_suite(write("doorsim_suite_head.yaml", R"(
scenarios:
  - scene: oak_lever_matte
  - scene: wall_plain
    head: look_at_handle
)"));
  EXPECT_EQ(s.scenarios[0].head.mode, HeadSpec::Mode::kDoorPrior);
  EXPECT_EQ(s.scenarios[0].head.text(), "door_prior");
  EXPECT_EQ(s.scenarios[1].head.mode, HeadSpec::Mode::kLookAtHandle);
  EXPECT_EQ(s.scenarios[0].provenance, "train");  // oak_panel: a family of the default dataset's train split
  EXPECT_DOUBLE_EQ(s.head_prior.along_m, 0.10);
  EXPECT_DOUBLE_EQ(s.head_prior.height_m, 0.05);
  EXPECT_DOUBLE_EQ(s.extrinsics_error.angle_deg, 0.5);
  EXPECT_DOUBLE_EQ(s.extrinsics_error.offset_m, 0.005);
  // A defaults' head is kept; door_prior can be said explicitly.
  const SuiteSpec d = load_suite(write("doorsim_suite_head2.yaml", R"(
defaults: {head: look_at_door}
head_prior: {along_m: 0.2}
extrinsics_error: {angle_deg: 0, offset_m: 0}
scenarios:
  - scene: oak_lever_matte
  - scene: wall_plain
    head: door_prior
)"));
  EXPECT_EQ(d.scenarios[0].head.mode, HeadSpec::Mode::kLookAtDoor);
  EXPECT_EQ(d.scenarios[1].head.mode, HeadSpec::Mode::kDoorPrior);
  EXPECT_DOUBLE_EQ(d.head_prior.along_m, 0.2);
  EXPECT_DOUBLE_EQ(d.head_prior.height_m, 0.05);
  EXPECT_DOUBLE_EQ(d.extrinsics_error.angle_deg, 0.0);
  // Strict keys and ranges.
  EXPECT_NE(error_of("head_prior: {along: 0.1}\nscenarios: [{scene: wall_plain}]\n").find("along"), std::string::npos);
  EXPECT_NE(error_of("head_prior: {height_m: 0.6}\nscenarios: [{scene: wall_plain}]\n").find("head_prior.height_m"),
            std::string::npos);
  EXPECT_NE(error_of("extrinsics_error: {angle_deg: -1}\nscenarios: [{scene: wall_plain}]\n").find("angle_deg"),
            std::string::npos);
  EXPECT_NE(error_of("extrinsics_error: {offset: 0.01}\nscenarios: [{scene: wall_plain}]\n").find("offset"),
            std::string::npos);
  EXPECT_NE(error_of("extrinsics_error: 0.5\nscenarios: [{scene: wall_plain}]\n").find("extrinsics_error"),
            std::string::npos);
}

TEST(DoorPrior, AimsAtTheDoorWithinItsBoxNeverAtTheHandle) {
  const HeadPrior prior;  // ±0.10 m along, ±0.05 m in height
  for (const char* name : {"oak_lever_matte", "office_knob_chrome", "oak_ajar_lever"}) {
    const scenes::SceneTruth truth = scenes::build_scene(scenes::resolve_scene(name)).truth;
    ASSERT_TRUE(truth.door.present) << name;
    const double s = truth.door.hinge_side == scenes::HingeSide::kLeft ? 1.0 : -1.0;
    const Eigen::Vector3d centre = truth.door.X_WD * Eigen::Vector3d(0, s * truth.door.width_m / 2, 1.0);
    const Eigen::Vector3d along_W = truth.door.X_WD.linear() * Eigen::Vector3d::UnitY();
    double min_along = 1, max_along = -1;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const Eigen::Vector3d p = door_prior_point(truth, prior, seed);
      EXPECT_EQ(p, door_prior_point(truth, prior, seed));  // a function of the seed
      const Eigen::Vector3d d = p - centre;
      const double along = d.dot(along_W);
      EXPECT_LE(std::abs(along), prior.along_m + 1e-12) << name;
      EXPECT_LE(std::abs(d.z()), prior.height_m + 1e-12) << name;
      EXPECT_NEAR(d.dot(truth.door.normal_W), 0.0, 1e-9) << name;  // in the leaf's face
      min_along = std::min(min_along, along), max_along = std::max(max_along, along);
      for (const auto& h : truth.handles) EXPECT_GT((p - h.p_WG).norm(), 0.15) << name << " " << seed;
    }
    EXPECT_LT(min_along, -0.05);  // the error spans its box
    EXPECT_GT(max_along, 0.05);
    EXPECT_NE(door_prior_point(truth, prior, 1), door_prior_point(truth, prior, 2));
  }
  const scenes::SceneTruth wall = scenes::build_scene(scenes::resolve_scene("wall_plain")).truth;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Eigen::Vector3d p = door_prior_point(wall, prior, seed);
    EXPECT_EQ(p.x(), 0.0);
    EXPECT_LE(std::abs(p.y()), 0.10);
    EXPECT_LE(std::abs(p.z() - 1.0), 0.05);
  }
  EXPECT_EQ(door_prior_point(wall, {0.0, 0.0}, 9), Eigen::Vector3d(0, 0, 1.0));
}

// The map's door opening (what the door-opening check is given): its centre moves across the wall
// by the aim's own `along` error, it is the frame's opening for an ajar leaf too, and every handle
// lies at least 5 cm inside it less that error, from any base pose; a wall has none.
TEST(DoorPrior, TheMapsOpeningHoldsEveryHandle) {
  const HeadPrior prior;
  for (const char* name : {"oak_lever_matte", "office_knob_chrome", "oak_ajar_lever"}) {
    const scenes::SceneTruth truth = scenes::build_scene(scenes::resolve_scene(name)).truth;
    ASSERT_FALSE(truth.handles.empty()) << name;
    const double s = truth.door.hinge_side == scenes::HingeSide::kLeft ? 1.0 : -1.0;
    const Eigen::Vector3d hinge_W = truth.door.X_WD.translation();
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      const Eigen::Isometry3d X_WB = robot_model::base_pose({0.7 + 0.008 * seed, 0.3 - 0.006 * seed, 0.007 * seed - 0.35});
      const auto opening = door_opening_prior(truth, prior, seed, X_WB);
      ASSERT_TRUE(opening) << name;
      EXPECT_DOUBLE_EQ(opening->width_m, truth.door.width_m);
      EXPECT_NEAR(opening->along_B.z(), 0.0, 1e-12);
      EXPECT_NEAR(std::abs((X_WB.linear() * opening->along_B).y()), 1.0, 1e-12) << name;  // along the wall, not the ajar leaf
      // The closed leaf's centre across W y, moved by the aim point's error (the same seed).
      const Eigen::Vector3d c_W = X_WB * opening->p_BO;
      const double aim_error = door_prior_point(truth, prior, seed).y() - (truth.door.X_WD * Eigen::Vector3d(0, s * truth.door.width_m / 2, 0)).y();
      if (truth.door.ajar_rad == 0.0) {
        EXPECT_NEAR(c_W.y() - (hinge_W.y() + s * truth.door.width_m / 2), aim_error, 1e-9) << name;
      }
      EXPECT_NEAR(std::abs(c_W.y() - hinge_W.y()), truth.door.width_m / 2, prior.along_m + 1e-9) << name;
      for (const auto& h : truth.handles) {
        const double beyond = perception::beyond_opening_m(*opening, X_WB.inverse() * h.p_WG);
        EXPECT_LT(beyond, prior.along_m - 0.05) << name << " " << seed;
        EXPECT_LT(beyond, perception::DetectorParams{}.door_opening_tolerance_m - 0.05) << name << " " << seed;
      }
    }
  }
  const scenes::SceneTruth wall = scenes::build_scene(scenes::resolve_scene("wall_plain")).truth;
  EXPECT_FALSE(door_opening_prior(wall, prior, 3, Eigen::Isometry3d::Identity()));
}

TEST(CalibrationError, DeterministicWithinBoundsAndZeroIsIdentity) {
  const ExtrinsicsError bounds;  // ±0.5°, ±5 mm
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const CalibrationError e = draw_calibration_error(bounds, seed);
    EXPECT_EQ(e.text(), draw_calibration_error(bounds, seed).text());
    for (double a : {e.roll_deg, e.pitch_deg, e.yaw_deg}) EXPECT_LE(std::abs(a), 0.5);
    for (double t : {e.x_m, e.y_m, e.z_m}) EXPECT_LE(std::abs(t), 0.005);
    const Eigen::AngleAxisd aa(e.X_err().linear());
    EXPECT_LE(aa.angle(), std::sqrt(3.0) * 0.5 * M_PI / 180 + 1e-12);
    EXPECT_FALSE(e.is_zero());
  }
  EXPECT_NE(draw_calibration_error(bounds, 1).text(), draw_calibration_error(bounds, 2).text());
  // The text is what `detect --extrinsics-error` parses: it rebuilds the same X_err exactly.
  const CalibrationError e = draw_calibration_error(bounds, 42);
  std::istringstream in(e.text());
  CalibrationError back;
  in >> back.roll_deg >> back.pitch_deg >> back.yaw_deg >> back.x_m >> back.y_m >> back.z_m;
  EXPECT_TRUE(back.X_err().matrix() == e.X_err().matrix());
  // Off: the identity, exactly, and no option in the reproduce command.
  const CalibrationError none = draw_calibration_error({0.0, 0.0}, 42);
  EXPECT_TRUE(none.is_zero());
  EXPECT_TRUE(none.X_err().matrix() == Eigen::Matrix4d::Identity());
  EXPECT_EQ(none.text(), "0 0 0 0 0 0");
  // Turning one error off leaves the other's draw as it was.
  const CalibrationError rot_only = draw_calibration_error({0.5, 0.0}, 42);
  EXPECT_EQ(rot_only.roll_deg, e.roll_deg);
  EXPECT_EQ(rot_only.x_m, 0.0);
}

TEST(Suite, ReproduceCommandCarriesTheDoorPriorJointsAndTheCalibration) {
  const SuiteSpec s = load_suite(write("doorsim_suite_repro.yaml", "scenarios: [{scene: oak_lever_matte}]\n"));
  ViewResult v;
  v.distance_m = 1.0;
  v.pan_deg = 3.25;
  v.tilt_deg = 17.5;
  v.sensor_seed = 11;
  const std::string cmd = reproduce_command(s, s.scenarios[0], v, "default", "triage/x");
  EXPECT_NE(cmd.find("--head '3.25 17.5'"), std::string::npos) << cmd;
  EXPECT_NE(cmd.find("--extrinsics-error '" + draw_calibration_error(s.extrinsics_error, 11).text() + "'"),
            std::string::npos)
      << cmd;
  SuiteSpec off = s;
  off.extrinsics_error = {0.0, 0.0};
  off.scenarios[0].head.mode = HeadSpec::Mode::kLookAtHandle;
  const std::string plain = reproduce_command(off, off.scenarios[0], v, "default", "triage/x");
  EXPECT_EQ(plain.find("--extrinsics-error"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("--head"), std::string::npos) << plain;
}

HandleOutcome outcome(const std::string& kind, const std::string& finish, bool found) {
  return {"f_" + kind, kind, finish, found, found ? "" : "not detected", ""};
}

// Views by hand: each handle outcome also counted in the view's totals.
ViewResult view_with(int index, const std::string& scenario, std::vector<HandleOutcome> handles, int fp = 0) {
  ViewResult v;
  v.view = index;
  v.scenario = scenario;
  v.handles = std::move(handles);
  v.handles_in_view = static_cast<int>(v.handles.size());
  for (const auto& h : v.handles) {
    if (h.found) {
      ++v.tp;
      v.grasp_errors_m.push_back(0.01);
      ++v.side_checked;
      ++v.side_correct;
    } else {
      ++v.misses;
      v.miss_causes.push_back(h.miss_cause);
    }
  }
  v.fp = fp;
  for (int i = 0; i < fp; ++i) v.fp_hits.push_back("wall"), v.fp_candidates.push_back(i);
  return v;
}

TEST(Gates, RecallLowerBoundAndPerKindAndFinish) {
  SuiteSpec s;
  s.name = "g";
  ScenarioSpec sc;
  sc.name = "a";
  s.scenarios = {sc};
  std::vector<ViewResult> views;
  for (int i = 0; i < 20; ++i) {
    // 20 levers (chrome) all found; 20 knobs (matte), 15 found.
    views.push_back(view_with(i, "a", {outcome("lever", "chrome", true), outcome("knob", "matte", i < 15)}));
  }
  const auto gates_of = [&](const Gates& g) {
    s.scenarios[0].gates = g;
    return build_report(s, views, "m", "");
  };
  // 35 of 40: lower bound clopper_pearson_lower(35, 40) ≈ 0.754.
  const double lb = clopper_pearson_lower(35, 40);
  Gates g;
  g.min_recall_lower_bound = lb - 1e-9;
  EXPECT_TRUE(gates_of(g).pass);
  g.min_recall_lower_bound = lb + 1e-6;
  SuiteReport r = gates_of(g);
  EXPECT_FALSE(r.pass);
  ASSERT_EQ(r.scenarios[0].gates.size(), 1u);
  EXPECT_EQ(r.scenarios[0].gates[0].gate, "min_recall_lower_bound");
  EXPECT_NEAR(r.scenarios[0].gates[0].value, lb, 1e-12);
  // By kind: levers 20/20 pass 0.9; knobs 15/20 = 0.75 fail 0.9.
  g = {};
  g.by_kind["lever"].min_recall = 0.9;
  EXPECT_TRUE(gates_of(g).pass);
  g.by_kind["knob"].min_recall = 0.75;
  EXPECT_TRUE(gates_of(g).pass);  // exactly at the limit
  g.by_kind["knob"].min_recall = 0.9;
  r = gates_of(g);
  EXPECT_FALSE(r.pass);
  int failed = 0;
  for (const auto& c : r.scenarios[0].gates) {
    failed += !c.pass;
    if (!c.pass) {
      EXPECT_EQ(c.gate, "by_kind.knob.min_recall") << c.reason;
    }
  }
  EXPECT_EQ(failed, 1);
  // By finish, with the lower bound.
  g = {};
  g.by_finish["chrome"].min_recall_lower_bound = clopper_pearson_lower(20, 20) - 1e-9;
  EXPECT_TRUE(gates_of(g).pass);
  g.by_finish["matte"].min_recall_lower_bound = 0.7;  // 15 of 20: lower bound ≈ 0.56
  r = gates_of(g);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.scenarios[0].gates.back().gate, "by_finish.matte.min_recall_lower_bound");
  // A named kind with no handle in view fails: its recall is undefined.
  g = {};
  g.by_kind["pull_bar"].min_recall = 0.5;
  r = gates_of(g);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.scenarios[0].gates[0].reason.find("no pull_bar handles in view"), std::string::npos)
      << r.scenarios[0].gates[0].reason;
}

TEST(Gates, ByKindAndFinishParseStrictly) {
  const SuiteSpec s = load_suite(write("doorsim_suite_kind_gates.yaml", R"(
defaults: {gates: {by_kind: {knob: {min_recall: 0.8}}}}
gates: {min_recall_lower_bound: 0.7, by_finish: {chrome: {min_recall_lower_bound: 0.6}}}
scenarios:
  - scene: oak_lever_matte
    gates: {by_kind: {lever: {min_recall: 0.9}}}
  - scene: wall_plain
)"));
  EXPECT_DOUBLE_EQ(*s.gates.min_recall_lower_bound, 0.7);
  EXPECT_DOUBLE_EQ(*s.gates.by_finish.at("chrome").min_recall_lower_bound, 0.6);
  EXPECT_DOUBLE_EQ(*s.scenarios[0].gates.by_kind.at("lever").min_recall, 0.9);
  EXPECT_DOUBLE_EQ(*s.scenarios[0].gates.by_kind.at("knob").min_recall, 0.8);  // the defaults' kept
  EXPECT_EQ(s.scenarios[1].gates.by_kind.size(), 1u);
  EXPECT_NE(error_of("gates: {by_kind: {doorknocker: {min_recall: 0.9}}}\nscenarios: [{scene: wall_plain}]\n")
                .find("doorknocker"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {by_kind: {light_switch: {min_recall: 0.9}}}\nscenarios: [{scene: wall_plain}]\n")
                .find("not a handle kind"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {by_finish: {gold: {min_recall: 0.9}}}\nscenarios: [{scene: wall_plain}]\n").find("gold"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {by_kind: {knob: {max_fp_rate: 0.1}}}\nscenarios: [{scene: wall_plain}]\n")
                .find("max_fp_rate"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {by_kind: {knob: {min_recall: 2}}}\nscenarios: [{scene: wall_plain}]\n")
                .find("by_kind.knob.min_recall"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {min_recall_lower_bound: 1.5}\nscenarios: [{scene: wall_plain}]\n")
                .find("min_recall_lower_bound"),
            std::string::npos);
  EXPECT_NE(error_of("gates: {by_kind: [knob]}\nscenarios: [{scene: wall_plain}]\n").find("by_kind"), std::string::npos);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Report, SplitsByProvenanceKindAndFinish) {
  SuiteSpec s;
  s.name = "split";
  ScenarioSpec a, b, c;
  a.name = "doors_test";
  a.provenance = "test";
  b.name = "doors_train";
  b.provenance = "train";
  c.name = "blank_wall";  // no handle: unseen by default
  s.scenarios = {a, b, c};
  HandleOutcome vetoed = outcome("lever", "chrome", false);
  vetoed.miss_cause = "geometry";
  vetoed.miss_detail = "lever/bar: 1.0 cm wide < 6.0 cm and 2.0 cm tall < 12.0 cm; a \"bar\"";
  std::vector<ViewResult> views = {
      view_with(0, "doors_test", {outcome("lever", "chrome", true), outcome("knob", "matte", false)}),
      view_with(1, "doors_test", {vetoed}, 1),
      view_with(2, "doors_train", {outcome("knob", "chrome", true)}),
      view_with(3, "blank_wall", {}),
      view_with(4, "blank_wall", {}, 2),
  };
  const SuiteReport r = build_report(s, views, "m", "");
  ASSERT_EQ(r.by_provenance.size(), 3u);
  EXPECT_EQ(r.by_provenance[0].name, "train");  // the discipline's order, not the alphabet's
  EXPECT_EQ(r.by_provenance[1].name, "test");
  EXPECT_EQ(r.by_provenance[2].name, "unseen");
  const GroupStats& test = r.by_provenance[1];
  EXPECT_EQ(test.views, 2);
  EXPECT_EQ(test.handles, 3);
  EXPECT_EQ(test.tp, 1);
  EXPECT_EQ(test.fp_views, 1);
  EXPECT_DOUBLE_EQ(test.fp_rate_upper95, clopper_pearson_upper(1, 2));
  EXPECT_DOUBLE_EQ(test.recall_lower95, clopper_pearson_lower(1, 3));
  EXPECT_EQ(r.by_provenance[2].views, 2);
  EXPECT_EQ(r.by_provenance[2].handles, 0);
  EXPECT_EQ(r.by_provenance[2].fp_views, 1);
  // By kind and finish over all views: levers 1/2 in 2 views, knobs 1/2 in 2 views; chrome 2/3, matte 0/1.
  const auto& kinds = r.total.by_kind;
  ASSERT_EQ(kinds.size(), 2u);
  EXPECT_EQ(kinds.at("lever").views, 2);
  EXPECT_EQ(kinds.at("lever").handles, 2);
  EXPECT_EQ(kinds.at("lever").found, 1);
  EXPECT_EQ(kinds.at("knob").handles, 2);
  EXPECT_EQ(kinds.at("knob").misses_by_cause.at("not detected"), 1);
  EXPECT_DOUBLE_EQ(kinds.at("knob").recall_upper95, clopper_pearson_upper(1, 2));
  EXPECT_EQ(r.total.by_finish.at("chrome").handles, 3);
  EXPECT_EQ(r.total.by_finish.at("chrome").found, 2);
  EXPECT_EQ(r.total.by_finish.at("chrome").views, 3);
  EXPECT_EQ(r.total.by_finish.at("matte").found, 0);
  EXPECT_TRUE(r.scenarios[2].by_kind.empty());

  const fs::path out = fs::temp_directory_path() / "doorsim_split_report";
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string md = write_reports(r, s, views, out);
  // The handle-less scenario: "–" for recall, grasp error and side, not 0.000 / 0.0 mm.
  const std::size_t row = md.find("| blank_wall |");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_EQ(line, "| blank_wall | 2 | 1 (0.500, ≤ 0.975) | – | 0 | 0 | – | – | — |") << line;
  EXPECT_NE(md.find("| test | 2 | 3 | 1 | 0.333 (1/3; "), std::string::npos) << md;
  EXPECT_NE(md.find("## By handle kind"), std::string::npos);
  EXPECT_NE(md.find("| lever | 2 | 2 | 1 | 0.500 (1/2; "), std::string::npos) << md;
  EXPECT_NE(md.find("## By finish"), std::string::npos);
  EXPECT_NE(md.find("| chrome | 3 | 3 | 2 | 0.667 (2/3; "), std::string::npos) << md;
  const std::string csv = read_text(out / "views.csv");
  EXPECT_EQ(csv.rfind("view,scenario,provenance,pose,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n0,doors_test,test,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",lever/chrome:found;knob/matte:not detected,\n"), std::string::npos) << csv;
  // A miss's reason: one quoted field, its quotes doubled, so the ";" and "," stay inside it.
  EXPECT_NE(csv.find(",lever/chrome:geometry,\"lever/bar: 1.0 cm wide < 6.0 cm and 2.0 cm tall < 12.0 cm; a \"\"bar\"\"\"\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n3,blank_wall,unseen,"), std::string::npos) << csv;
  const std::string junit = read_text(out / "junit.xml");
  EXPECT_NE(junit.find("tests=\"7\""), std::string::npos) << junit;  // 3 scenarios + suite + 3 provenances
  EXPECT_NE(junit.find("name=\"(provenance test)\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("1 of 3 handles in view found"), std::string::npos) << junit;
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;
  const nlohmann::json j = nlohmann::json::parse(read_text(out / "report.json"));
  ASSERT_EQ(j.at("by_provenance").size(), 3u);
  EXPECT_EQ(j["by_provenance"][1]["name"], "test");
  EXPECT_EQ(j["total"]["by_kind"]["lever"]["found"], 1);
  EXPECT_EQ(j["total"]["by_finish"]["chrome"]["handles_in_view"], 3);
  // A pure function of (suite, sorted views): the same bytes again.
  fs::create_directories(out / "again");
  write_reports(build_report(s, views, "m", ""), s, views, out / "again");
  EXPECT_EQ(read_text(out / "again" / "report.json"), read_text(out / "report.json"));
  if (!HasFailure()) fs::remove_all(out);
}

}  // namespace
}  // namespace doorsim::scenarios
