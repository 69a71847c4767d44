#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/handle_geometry.h"

using namespace doorsim::perception;

namespace {
Candidate candidate(CandidateKind kind, double width_m, double height_m, double depth_m) {
  Candidate c;
  c.kind = kind;
  c.extent_m = Eigen::Vector3d(width_m, height_m, depth_m);
  return c;
}
}  // namespace

TEST(HandleGeometry, KnobsOfTheCataloguesSizesPass) {
  const DetectorParams p;
  for (double d : {0.035, 0.056, 0.08}) EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, d, d, 0.07), 1, p), "") << d;
  // Reflective knobs' holes, measured over 0.7–1.5 m and ±40° (7.9 × 9.4 cm … 9.9 × 12.5 cm).
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.099, 0.125, 0.0), 1, p), "");
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.079, 0.094, 0.0), 1, p), "");
}

TEST(HandleGeometry, AReflectiveKnobMayBeTallerThanWideButALeverIsTooWideForAKnob) {
  const DetectorParams p;
  // Chrome knobs at 0.7 m, the head looking down on them (safety suite): 6–10 cm wide, 12.5–14.7 cm
  // tall — accepted; chrome levers answered as knobs: 14.8–16.5 cm wide — not knobs.
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.064, 0.147, 0.0), 1, p), "");
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.103, 0.133, 0.0), 1, p), "");
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.148, 0.134, 0.0), 1, p).find("wide > 13.0 cm"),
            std::string::npos);
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.165, 0.119, 0.0), 1, p), "");
  // Taller than any knob's stretched hole.
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.08, 0.18, 0.0), 1, p).find("tall > 17.0 cm"),
            std::string::npos);
  // Both limits belong to the knobs.
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, p.knob_max_width_m, p.knob_max_height_m, 0.05), 1, p), "");
}

TEST(HandleGeometry, WhatTheSafetySuitesFalsePositivesWereIsRejected) {
  const DetectorParams p;
  // Measured extents of accepted "knobs" that were not (safety suite, before the check).
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.005, 0.098, 0.092), 1, p).find("across < 2.5 cm"),
            std::string::npos);  // a sliver at the plane's edge
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.023, 0.032, 0.061), 1, p), "");   // coat hook
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.014, 0.030, 0.0), 1, p), "");  // small blob
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.141, 0.099, 0.0), 1, p).find("wide > 13.0 cm"),
            std::string::npos);  // a reflection merged into a hole larger than any knob
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.077, 0.063, 0.024), 1, p).find("off the door"),
            std::string::npos);  // a switch plate
  // Deadbolts: a reflective one's hole (flat: no parallax stretch), a solid one's thumbturn.
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.063, 0.067, 0.0), 1, p).find("hole"),
            std::string::npos);
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.054, 0.054, 0.039), 1, p).find("off the door"),
            std::string::npos);
  // Accepted "levers/bars": a small blob, a card reader.
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSpecular, 0.028, 0.013, 0.0), 2, p), "");
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.062, 0.097, 0.040), 2, p).find("wide"),
            std::string::npos);
}

TEST(HandleGeometry, LeversAreWideAndBarsAreTall) {
  const DetectorParams p;
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.13, 0.03, 0.07), 2, p), "");  // lever
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.03, 0.25, 0.07), 2, p), "");  // pull bar
  EXPECT_NE(implausible_handle_geometry(candidate(CandidateKind::kSolid, 0.13, 0.03, 0.02), 2, p), "");  // flat: a plate
  // The boundaries belong to the handles.
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, p.lever_min_width_m, 0.02, p.handle_min_depth_m), 2, p), "");
  EXPECT_EQ(implausible_handle_geometry(candidate(CandidateKind::kSolid, p.knob_min_width_m, p.knob_max_width_m, 0.05), 1, p), "");
}

// With knob_hole_min_glint_px set, a knob's hole needs that many returns in front of the door
// inside it (a convex chrome knob's glint); a lever's hole does not (a bar's glint needs a view
// along its normal), and a solid candidate or an unmeasured hole (-1) is not checked.
TEST(HandleGeometry, AKnobsHoleWithoutAGlintIsAFlatFitting) {
  DetectorParams p;
  Candidate hole = candidate(CandidateKind::kSpecular, 0.065, 0.095, 0.0);  // a card reader's size
  hole.glint_px = 0;
  EXPECT_EQ(implausible_handle_geometry(hole, 1, p), "");  // off by default
  p.knob_hole_min_glint_px = 2;
  EXPECT_NE(implausible_handle_geometry(hole, 1, p).find("no glint"), std::string::npos);
  hole.glint_px = 1;
  EXPECT_NE(implausible_handle_geometry(hole, 1, p), "");
  hole.glint_px = 2;
  EXPECT_EQ(implausible_handle_geometry(hole, 1, p), "");
  hole.glint_px = 0;
  hole.extent_m.x() = 0.12;  // a lever's size
  EXPECT_EQ(implausible_handle_geometry(hole, 2, p), "");
  hole.glint_px = -1;
  EXPECT_EQ(implausible_handle_geometry(hole, 1, p), "");
  Candidate solid = candidate(CandidateKind::kSolid, 0.05, 0.05, 0.07);
  solid.glint_px = 0;
  EXPECT_EQ(implausible_handle_geometry(solid, 1, p), "");
}

TEST(HandleGeometry, TypeZeroAndADisabledCheckAlwaysPass) {
  DetectorParams p;
  const Candidate sliver = candidate(CandidateKind::kSolid, 0.005, 0.098, 0.01);
  EXPECT_EQ(implausible_handle_geometry(sliver, 0, p), "");
  p.geometry_gate = false;
  EXPECT_EQ(implausible_handle_geometry(sliver, 1, p), "");
  EXPECT_EQ(implausible_handle_geometry(sliver, 2, p), "");
}

TEST(HandleGeometry, LimitsLoadFromYamlAndBadOnesAreInputErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_handle_geometry_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& text) {
    std::ofstream(dir / "p.yaml") << text;
    return dir / "p.yaml";
  };
  const DetectorParams p =
      load_detector_params(write("geometry_gate: false\nknob_max_width_m: 0.2\nknob_max_height_m: 0.25\nbar_min_height_m: 0.1\n"));
  EXPECT_FALSE(p.geometry_gate);
  EXPECT_DOUBLE_EQ(p.knob_max_width_m, 0.2);
  EXPECT_DOUBLE_EQ(p.knob_max_height_m, 0.25);
  EXPECT_DOUBLE_EQ(p.bar_min_height_m, 0.1);
  try {
    load_detector_params(write("knob_min_width_m: 0.2\nknob_max_width_m: 0.1\n"));
    FAIL() << "accepted knob_max_width_m < knob_min_width_m";
  } catch (const doorsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("knob_max_width_m"), std::string::npos);
  }
  EXPECT_THROW(load_detector_params(write("handle_min_depth_m: -1\n")), doorsim::InputError);
  // The door-context check: on by default, and its edge distance no farther than the side estimator looks.
  EXPECT_TRUE(DetectorParams{}.require_door_edge);
  EXPECT_FALSE(load_detector_params(write("require_door_edge: false\n")).require_door_edge);
  EXPECT_FALSE(load_detector_params(write("border_gate: false\n")).border_gate);
  EXPECT_TRUE(DetectorParams{}.one_handle_per_door);
  EXPECT_FALSE(load_detector_params(write("one_handle_per_door: false\n")).one_handle_per_door);
  EXPECT_TRUE(DetectorParams{}.one_handle_counts_unsure);
  EXPECT_FALSE(load_detector_params(write("one_handle_counts_unsure: false\n")).one_handle_counts_unsure);
  EXPECT_DOUBLE_EQ(DetectorParams{}.one_handle_type0_lead_m, 0.04);  // since session 24
  EXPECT_EQ(load_detector_params(write("one_handle_type0_lead_m: 0\n")).one_handle_type0_lead_m, 0.0);  // off
  EXPECT_DOUBLE_EQ(load_detector_params(write("one_handle_type0_lead_m: 0.15\n")).one_handle_type0_lead_m, 0.15);
  EXPECT_THROW(load_detector_params(write("one_handle_type0_lead_m: -0.1\n")), doorsim::InputError);
  EXPECT_EQ(load_detector_params(write("border_margin_px: 5\n")).border_margin_px, 5);
  EXPECT_THROW(load_detector_params(write("border_margin_px: -1\n")), doorsim::InputError);
  EXPECT_DOUBLE_EQ(load_detector_params(write("door_edge_max_distance_m: 0.3\n")).door_edge_max_distance_m, 0.3);
  try {
    load_detector_params(write("door_edge_max_distance_m: 0.5\n"));
    FAIL() << "accepted door_edge_max_distance_m > side_max_edge_distance_m";
  } catch (const doorsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("door_edge_max_distance_m"), std::string::npos);
  }
  EXPECT_THROW(load_detector_params(write("knob_max_height_m: 0.02\n")), doorsim::InputError);  // < knob_min_width_m
  EXPECT_THROW(load_detector_params(write("knob_max_edge_distance_m: -0.1\n")), doorsim::InputError);
  EXPECT_THROW(load_detector_params(write("knob_max_edge_distance_m: near\n")), doorsim::InputError);
  EXPECT_DOUBLE_EQ(load_detector_params(write("knob_max_edge_distance_m: 0.15\n")).knob_max_edge_distance_m, 0.15);
  std::filesystem::remove_all(dir);
}
