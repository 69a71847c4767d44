#include <gtest/gtest.h>

#include "doorsim/scenarios/classify_candidates.h"
#include "hand_made_decision.h"

using namespace doorsim;
using doorsim::testing::decision;

namespace {
perception::Candidate candidate(double width_m, double height_m, double depth_m) {
  perception::Candidate c;
  c.extent_m = Eigen::Vector3d(width_m, height_m, depth_m);
  return c;
}
}  // namespace

TEST(HandleGeometryVeto, OnlyAcceptedHandlesWithoutAHandlesSizeBecomeUnsure) {
  perception::Detection det;
  det.candidates = {candidate(0.056, 0.056, 0.07),   // a knob
                    candidate(0.01, 0.03, 0.06),     // a coat hook
                    candidate(0.01, 0.03, 0.06),     // the same, answered Type 0
                    candidate(0.01, 0.03, 0.06)};    // the same, already unsure
  std::vector<ensemble::Decision> d = {decision(1, true), decision(1, true), decision(0, true), decision(1, false)};
  scenarios::apply_handle_geometry(det, perception::DetectorParams{}, d);
  EXPECT_TRUE(d[0].is_handle());
  EXPECT_TRUE(d[0].veto.empty());
  EXPECT_FALSE(d[1].is_handle());
  EXPECT_EQ(d[1].label(), "unsure");
  EXPECT_NE(d[1].veto.find("knob"), std::string::npos);
  EXPECT_EQ(d[2].label(), "type0");
  EXPECT_TRUE(d[2].veto.empty());
  EXPECT_EQ(d[3].label(), "unsure");
  EXPECT_TRUE(d[3].veto.empty());

  perception::DetectorParams off;
  off.geometry_gate = false;
  std::vector<ensemble::Decision> kept = {decision(1, true), decision(1, true)};
  det.candidates.resize(2);
  scenarios::apply_handle_geometry(det, off, kept);
  EXPECT_TRUE(kept[1].is_handle());
}
