// Hand labels for recorded frames: the CSV reader and the scoring of one frame against them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/hand_labels.h"

namespace doorsim::scenarios {
namespace {
namespace fs = std::filesystem;

fs::path write(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / "doorsim_hand_labels_test.csv";
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& text) {
  try {
    load_hand_labels(write(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HandLabels, ReadsHandlesAndNoHandleFrames) {
  const auto l = load_hand_labels(write("# recorded 2026-12-01\nframe,u_px,v_px,type\n0001,320.5,240,2\n0001,100,200,1\n\n0002,,,none\n"));
  ASSERT_EQ(l.size(), 2u);
  ASSERT_EQ(l.at("0001").handles.size(), 2u);
  EXPECT_DOUBLE_EQ(l.at("0001").handles[0].u_px, 320.5);
  EXPECT_EQ(l.at("0001").handles[1].type, 1);
  EXPECT_EQ(l.at("0001").handles[1].line, 4);
  EXPECT_TRUE(l.at("0002").no_handle);
  EXPECT_NE(error_of("frame,u_px,v_px,type\n0001,abc,2,1\n").find(":2: u_px = 'abc'"), std::string::npos);
  EXPECT_NE(error_of("frame,u_px,v_px,type\n0001,1,2,lever\n").find(":2: type = 'lever'"), std::string::npos);
  EXPECT_NE(error_of("frame,u_px,v_px,type\n0001,1,2,none\n").find("u_px/v_px"), std::string::npos);
  EXPECT_NE(error_of("frame,u_px,v_px,type\n0001,,,none\n0001,1,2,1\n").find(":3: frame = '0001'"), std::string::npos);
  EXPECT_NE(error_of("frame,u_px,v_px\n").find(":1: header"), std::string::npos);
  EXPECT_NE(error_of("").find("empty labels file"), std::string::npos);
  EXPECT_NE(error_of("frame,u_px,v_px,type\n").find("no labelled frame"), std::string::npos);
}

ensemble::Decision answer(int type, bool accepted) {
  ensemble::Decision d;
  d.type = type;
  d.accepted = accepted;
  return d;
}

TEST(HandLabels, ScoresAcceptedAnswersAndLabelledHandles) {
  // Camera = base (X_BC identity): a grasp point (x, y, 1) m projects to (cx + fx x, cy + fy y).
  const auto k = robot_model::CameraIntrinsics::xtion();
  const Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  perception::Detection det;
  const auto at = [&](double u, double v) {
    perception::Candidate c;
    c.p_BG = Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
    return c;
  };
  det.candidates = {at(300, 200), at(500, 100), at(105, 410), at(400, 400), at(600, 50)};
  FrameLabels labels;
  labels.handles = {{310, 205, 2, 2}, {100, 400, 1, 3}, {400, 410, 2, 4}};
  ensemble::Decision far = answer(2, false);
  far.out_of_envelope = "too far";
  const std::vector<ensemble::Decision> d = {answer(2, true),  // on label 0 (11 px off): found
                                             answer(2, true),  // on nothing: a false positive
                                             answer(2, true),  // on label 1, a knob: wrong type
                                             answer(2, false), // on label 2 but unsure: a miss "below margin"
                                             far};
  const LabelScore s = score_against_labels(det, d, X_BC, k, labels);
  EXPECT_EQ(s.accepted, 3);
  EXPECT_EQ(s.correct, 2);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.fp_candidates, std::vector<int>{1});
  EXPECT_EQ(s.wrong_type, 1);
  EXPECT_EQ(s.found, 1);
  EXPECT_EQ(s.out_of_envelope, 1);
  EXPECT_EQ(s.missed_labels, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.miss_causes, (std::vector<std::string>{"wrong type", "below margin"}));
  // A smaller radius: the first answer (11 px off) no longer matches.
  const LabelScore tight = score_against_labels(det, d, X_BC, k, labels, 5.0);
  EXPECT_EQ(tight.found, 0);
  EXPECT_EQ(tight.fp, 3);
  // On a "none" frame every accepted answer is a false positive.
  FrameLabels none;
  none.no_handle = true;
  EXPECT_EQ(score_against_labels(det, d, X_BC, k, none).fp, 3);
}

}  // namespace
}  // namespace doorsim::scenarios
