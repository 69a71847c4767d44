#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/training_run.h"

#include "doorsim/scenarios/candidate_sizes.h"
#include "doorsim/perception/handle_geometry.h"
#include "doorsim/scenarios/classify_candidates.h"
#include "doorsim/scenarios/dataset.h"
#include "doorsim/scenarios/miss_cause.h"
#include "hand_made_decision.h"
#include "synthetic_ensemble.h"

using namespace doorsim;
using doorsim::testing::decision;

namespace {
perception::Candidate candidate(double width_m, double height_m, double depth_m) {
  perception::Candidate c;
  c.extent_m = Eigen::Vector3d(width_m, height_m, depth_m);
  return c;
}

// … with the distance the side estimator measured to its door edge.
perception::Candidate candidate_at(double width_m, double height_m, double depth_m, double edge_m) {
  perception::Candidate c = candidate(width_m, height_m, depth_m);
  c.edge_distance_m = edge_m;
  return c;
}

// Whether candidate 0 (the bar) is still an accepted handle once one handle per door has run.
bool bar_accepted(const perception::Detection& det, const perception::DetectorParams& params,
                  std::vector<ensemble::Decision> decisions) {
  scenarios::apply_one_handle_per_door(det, params, decisions);
  return decisions[0].is_handle();
}

// A dataset folder for a manifest written by hand, removed when the test ends (also on a failed
// ASSERT).
struct ManifestFolder {
  explicit ManifestFolder(const std::string& name) : dir(std::filesystem::temp_directory_path() / name) {
    std::filesystem::create_directories(dir);
  }
  ~ManifestFolder() { std::filesystem::remove_all(dir); }
  // The val split of `manifest` (the whole file, header included), written as the folder's manifest.
  ensemble::LabelledImages read_val(const std::string& manifest) const {
    std::ofstream(dir / "manifest.csv") << manifest;
    return ensemble::read_split(dir, "val");
  }
  std::filesystem::path dir;
};

// A manifest's header up to beyond_opening_m (session 17); the top-width test appends its column.
const std::string kManifestHeaderToOpening =
    "image,split,label,scene,family,variant,view,candidate,kind,distance_m,lateral_m,yaw_deg,sensor_seed,"
    "nearest_handle_m,extent_x_m,extent_y_m,extent_z_m,off_grasp,hit,edge_distance_m,beyond_opening_m";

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

namespace {

// The decisions after the door-edge check with these parameters.
std::vector<ensemble::Decision> after_door_edge(const perception::Detection& det, const perception::DetectorParams& params,
                                                std::vector<ensemble::Decision> decisions) {
  scenarios::apply_door_edge(det, params, decisions);
  return decisions;
}

}  // namespace

// A towel bar in the middle of a leaf is a pull bar's shape: what tells them apart is that a
// handle sits by the door's edge.
TEST(DoorEdgeCheck, AHandleAnswerWithNoDoorEdgeNearBecomesUnsure) {
  perception::Detection det;
  det.candidates = {candidate(0.2, 0.03, 0.06), candidate(0.3, 0.03, 0.06), candidate(0.3, 0.03, 0.06),
                    candidate(0.3, 0.03, 0.06), candidate(0.3, 0.03, 0.06)};
  det.candidates[0].edge_distance_m = 0.12;  // a lever 12 cm from the latch edge
  det.candidates[0].side = perception::HandleSide::kRight;
  det.candidates[1].edge_distance_m = 0.37;  // an edge, but farther than asked for below
  det.candidates[1].side = perception::HandleSide::kLeft;
  // 2: no edge within side_max_edge_distance_m (side unknown, distance NaN); 3: the same, Type 0;
  // 4: the same, already unsure.
  std::vector<ensemble::Decision> d = {decision(2, true), decision(2, true), decision(2, true), decision(0, true),
                                       decision(2, false)};
  std::vector<ensemble::Decision> base = d;
  scenarios::apply_door_edge(det, perception::DetectorParams{}, d);
  EXPECT_TRUE(d[0].is_handle());
  EXPECT_TRUE(d[1].is_handle());
  EXPECT_FALSE(d[2].is_handle());
  EXPECT_EQ(d[2].label(), "unsure");
  EXPECT_TRUE(d[2].door_context);
  EXPECT_NE(d[2].veto.find("no door edge within 40 cm"), std::string::npos) << d[2].veto;
  EXPECT_EQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(d[2])), std::string("door context"));
  EXPECT_EQ(d[3].label(), "type0");
  EXPECT_FALSE(d[3].door_context);
  EXPECT_FALSE(d[4].door_context);

  perception::DetectorParams near;
  near.door_edge_max_distance_m = 0.30;
  const std::vector<ensemble::Decision> n = after_door_edge(det, near, base);
  EXPECT_TRUE(n[0].is_handle());
  EXPECT_FALSE(n[1].is_handle());
  EXPECT_NE(n[1].veto.find("37 cm away > door_edge_max_distance_m 30 cm"), std::string::npos) << n[1].veto;

  perception::DetectorParams off;
  off.require_door_edge = false;
  const std::vector<ensemble::Decision> kept = after_door_edge(det, off, base);
  EXPECT_TRUE(kept[2].is_handle());
}

// A knob's grasp point is its spindle, at the backset (6–7 cm) from the latch edge: with
// knob_max_edge_distance_m a Type 1 answer whose edge is farther (a door stop 25 cm off) becomes
// "unsure" with the key in the reason, a lever's (Type 2) answer at that distance stays, and a
// knob at 7 cm stays; the limit never loosens door_edge_max_distance_m.
TEST(DoorEdgeCheck, AKnobAnswerFartherFromTheEdgeThanABacksetBecomesUnsure) {
  perception::Detection det;
  det.candidates = {candidate(0.05, 0.05, 0.06), candidate(0.04, 0.04, 0.09), candidate(0.15, 0.03, 0.06),
                    candidate(0.05, 0.05, 0.06)};
  det.candidates[0].edge_distance_m = 0.07;  // a knob at its backset
  det.candidates[1].edge_distance_m = 0.25;  // a door stop mid-leaf
  det.candidates[2].edge_distance_m = 0.25;  // a lever's grip reaching away from its rose
  det.candidates[3].edge_distance_m = 0.35;  // a knob-sized fitting 35 cm off
  const std::vector<ensemble::Decision> base = {decision(1, true), decision(1, true), decision(2, true), decision(1, true)};
  perception::DetectorParams params;
  params.knob_max_edge_distance_m = 0.12;
  const std::vector<ensemble::Decision> d = after_door_edge(det, params, base);
  EXPECT_TRUE(d[0].is_handle());
  EXPECT_FALSE(d[1].is_handle());
  EXPECT_TRUE(d[1].door_context);
  EXPECT_NE(d[1].veto.find("25 cm away > knob_max_edge_distance_m 12 cm"), std::string::npos) << d[1].veto;
  EXPECT_TRUE(d[2].is_handle());
  EXPECT_FALSE(d[3].is_handle());

  perception::DetectorParams off;  // 0: only door_edge_max_distance_m, 40 cm
  off.knob_max_edge_distance_m = 0.0;
  const std::vector<ensemble::Decision> o = after_door_edge(det, off, base);
  EXPECT_TRUE(o[1].is_handle());
  EXPECT_TRUE(o[3].is_handle());

  perception::DetectorParams loose;  // never farther than door_edge_max_distance_m
  loose.knob_max_edge_distance_m = 0.60;
  loose.door_edge_max_distance_m = 0.30;
  const std::vector<ensemble::Decision> l = after_door_edge(det, loose, base);
  EXPECT_TRUE(l[1].is_handle());
  EXPECT_FALSE(l[3].is_handle());
  EXPECT_NE(l[3].veto.find("35 cm away > door_edge_max_distance_m 30 cm"), std::string::npos) << l[3].veto;
}

// The map's door opening, 90 cm wide, 1 m ahead across B's y: a lever 5 cm inside its latch edge
// stays a handle; a towel bar on the wall 17 cm past it, and a thermostat 60 cm past the other
// side, become "unsure" with the reason; a Type 0 answer is left alone; with the check off, all stay.
TEST(DoorOpeningCheck, AHandleAnswerBeyondTheMapsOpeningBecomesUnsure) {
  const perception::DoorOpening opening = perception::door_opening_from(1.0, 0.0, 0.9, 90.0);
  EXPECT_NEAR(perception::beyond_opening_m(opening, Eigen::Vector3d(0.98, 0.40, 1.0)), -0.05, 1e-12);
  EXPECT_NEAR(perception::beyond_opening_m(opening, Eigen::Vector3d(1.2, -0.45, 0.2)), 0.0, 1e-12);  // height, depth: no matter
  perception::Detection det;
  det.candidates = {candidate(0.12, 0.03, 0.06), candidate(0.4, 0.03, 0.08), candidate(0.08, 0.08, 0.02),
                    candidate(0.4, 0.03, 0.08)};
  det.candidates[0].p_BG = Eigen::Vector3d(0.98, 0.40, 1.0);
  det.candidates[1].p_BG = Eigen::Vector3d(1.0, 0.62, 1.0);
  det.candidates[2].p_BG = Eigen::Vector3d(1.0, -1.05, 1.5);
  det.candidates[3].p_BG = Eigen::Vector3d(1.0, 0.62, 1.0);
  std::vector<ensemble::Decision> d = {decision(2, true), decision(2, true), decision(1, true), decision(0, true)};
  const std::vector<ensemble::Decision> base = d;
  scenarios::apply_door_opening(det, perception::DetectorParams{}, opening, d);
  EXPECT_TRUE(d[0].is_handle());
  EXPECT_FALSE(d[1].is_handle());
  EXPECT_TRUE(d[1].door_context);
  EXPECT_NE(d[1].veto.find("17 cm beyond the map's door opening > door_opening_tolerance_m 10 cm"), std::string::npos) << d[1].veto;
  EXPECT_EQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(d[1])), std::string("door context"));
  EXPECT_FALSE(d[2].is_handle());
  EXPECT_NE(d[2].veto.find("60 cm beyond"), std::string::npos) << d[2].veto;
  EXPECT_EQ(d[3].label(), "type0");
  EXPECT_FALSE(d[3].door_context);

  perception::DetectorParams wide;
  wide.door_opening_tolerance_m = 0.20;
  std::vector<ensemble::Decision> w = base;
  scenarios::apply_door_opening(det, wide, opening, w);
  EXPECT_TRUE(w[1].is_handle());
  EXPECT_FALSE(w[2].is_handle());

  perception::DetectorParams off;
  off.door_opening_gate = false;
  std::vector<ensemble::Decision> kept = base;
  scenarios::apply_door_opening(det, off, opening, kept);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(kept[static_cast<std::size_t>(i)].is_handle()) << i;

  // The opening as its text gives it back, for a reproduce command: the same doubles.
  const perception::DoorOpening odd = perception::door_opening_from(1.2345678901, -0.3, 0.8123, 97.3);
  const perception::DoorOpening back = perception::via_text(odd);
  EXPECT_EQ(perception::door_opening_text(back), perception::door_opening_text(odd));
  EXPECT_EQ(back.p_BO, odd.p_BO);
  EXPECT_EQ(back.width_m, odd.width_m);
}

// A knob at the latch edge and a towel bar 20 cm further in, both answered handles, on one door;
// a lever on another plane (a second door), and a Type 0 answer that does not compete.
TEST(OneHandlePerDoor, OnlyTheAnswerNearestItsDoorEdgeStaysAccepted) {
  perception::Detection det;
  det.candidates = {candidate(0.35, 0.03, 0.06), candidate(0.06, 0.06, 0.07), candidate(0.12, 0.03, 0.06),
                    candidate(0.06, 0.06, 0.07)};
  det.candidates[0].edge_distance_m = 0.27;  // the bar
  det.candidates[1].edge_distance_m = 0.07;  // the knob
  det.candidates[2].edge_distance_m = 0.30;  // the lever, on plane 1
  det.candidates[2].plane_index = 1;
  det.candidates[3].edge_distance_m = 0.02;  // answered Type 0
  std::vector<ensemble::Decision> d = {decision(2, true), decision(1, true), decision(2, true), decision(0, true)};
  const std::vector<ensemble::Decision> base = d;
  scenarios::apply_one_handle_per_door(det, perception::DetectorParams{}, d);
  EXPECT_FALSE(d[0].is_handle());
  EXPECT_TRUE(d[0].door_context);
  EXPECT_NE(d[0].veto.find("another handle on this door is nearer its edge (candidate 1, 7 cm against 27 cm)"),
            std::string::npos) << d[0].veto;
  EXPECT_TRUE(d[1].is_handle());
  EXPECT_TRUE(d[2].is_handle());  // alone on its plane
  EXPECT_EQ(d[3].label(), "type0");
  EXPECT_FALSE(d[3].door_context);
  // Whatever order the candidates come in.
  perception::Detection swapped = det;
  std::swap(swapped.candidates[0], swapped.candidates[1]);
  std::vector<ensemble::Decision> e = {decision(1, true), decision(2, true), decision(2, true), decision(0, true)};
  scenarios::apply_one_handle_per_door(swapped, perception::DetectorParams{}, e);
  EXPECT_TRUE(e[0].is_handle());
  EXPECT_FALSE(e[1].is_handle());
  perception::DetectorParams off;
  off.one_handle_per_door = false;
  std::vector<ensemble::Decision> kept = base;
  scenarios::apply_one_handle_per_door(det, off, kept);
  EXPECT_TRUE(kept[0].is_handle());
}

// The door's knob, nearer the edge, answered Type 1 below its margin ("unsure"), and a towel bar
// 27 cm from the edge accepted as Type 2: the missed knob still claims the door, so the bar is
// turned "unsure". A knob the geometry check vetoed does not; nor does any with the option off.
TEST(OneHandlePerDoor, AnUnsureAnswerNearerTheEdgeStillClaimsTheDoor) {
  perception::Detection det;
  det.candidates = {candidate_at(0.35, 0.03, 0.06, 0.27) /* the bar */, candidate_at(0.06, 0.06, 0.07, 0.07) /* the knob */};
  const std::vector<ensemble::Decision> base = {decision(2, true), decision(1, false)};
  std::vector<ensemble::Decision> d = base;
  scenarios::apply_one_handle_per_door(det, perception::DetectorParams{}, d);
  EXPECT_FALSE(d[0].is_handle());
  EXPECT_TRUE(d[0].door_context);
  EXPECT_NE(d[0].veto.find("another unsure handle answer on this door is nearer its edge (candidate 1, 7 cm against 27 cm)"),
            std::string::npos) << d[0].veto;
  EXPECT_EQ(d[1].label(), "unsure");  // the knob is not accepted by it
  EXPECT_FALSE(d[1].door_context);

  std::vector<ensemble::Decision> vetoed = base;
  vetoed[1].veto = "knob: 1.8 cm across < 3.0 cm";
  scenarios::apply_one_handle_per_door(det, perception::DetectorParams{}, vetoed);
  EXPECT_TRUE(vetoed[0].is_handle());
  // The run's checks are asked only of answers above the margin: an unsure Type 1 or 2 answer on
  // a fragment 1.8 cm across, of no handle's size for either type, still claims the door (session
  // 22: asking the geometry check of it too let two more towel bars through).
  perception::Detection fragment = det;
  fragment.candidates[1] = candidate(0.018, 0.06, 0.07);
  fragment.candidates[1].edge_distance_m = 0.07;
  ASSERT_FALSE(perception::implausible_handle_geometry(fragment.candidates[1], 1, perception::DetectorParams{}).empty());
  for (int type : {1, 2}) {
    std::vector<ensemble::Decision> small = {decision(2, true), decision(type, false)};
    scenarios::apply_one_handle_per_door(fragment, perception::DetectorParams{}, small);
    EXPECT_FALSE(small[0].is_handle()) << type;
  }

  perception::DetectorParams off;
  off.one_handle_counts_unsure = false;
  std::vector<ensemble::Decision> kept = base;
  scenarios::apply_one_handle_per_door(det, off, kept);
  EXPECT_TRUE(kept[0].is_handle());
  // A Type 0 answer that ends nearer the edge than the bar by less than one_handle_type0_lead_m
  // does not compete (below): the knob 6 cm across 9 cm from the edge ends at 6 cm, the bar at 9.5.
  perception::Detection farther = det;
  farther.candidates[1].edge_distance_m = 0.09;
  EXPECT_TRUE(bar_accepted(farther, perception::DetectorParams{}, {decision(2, true), decision(0, true)}));
}

// dev3's gen_0300805 (session 24): the door's lever, 13 cm from the edge, answered Type 0, and a
// towel bar 30 cm wide centred 34 cm from it (its near end at 19 cm) accepted as Type 2. With
// one_handle_type0_lead_m the lever claims the door: the bar is turned "unsure". Not a Type 0
// answer that ends less than the lead nearer the edge than the bar, nor one touching the edge,
// nor one of no handle's size (the geometry check's reason) or outside the envelope, nor one on
// another plane; nor against an answer taller than wide (a vertical pull bar).
TEST(OneHandlePerDoor, AHandleSizedType0AnswerClearlyNearerTheEdgeClaimsTheDoor) {
  // dev3's gen_0300805: the bar 30 cm wide centred 34 cm from the edge (near end 19 cm), the lever
  // 12.6 cm wide with its grasp point 13 cm from it (near end 7 cm).
  perception::Detection det;
  det.candidates = {candidate_at(0.30, 0.04, 0.077, 0.34) /* the bar */, candidate_at(0.126, 0.019, 0.089, 0.13) /* the lever */};
  const std::vector<ensemble::Decision> base = {decision(2, true), decision(0, true)};
  perception::DetectorParams lead;
  lead.one_handle_type0_lead_m = 0.04;
  std::vector<ensemble::Decision> d = base;
  scenarios::apply_one_handle_per_door(det, lead, d);
  EXPECT_FALSE(d[0].is_handle());
  EXPECT_TRUE(d[0].door_context);
  EXPECT_NE(d[0].veto.find("answered Type 0 ends 4 cm or more nearer this door's edge than this answer (candidate 1, "
                           "near ends 7 cm against 19 cm)"),
            std::string::npos) << d[0].veto;
  EXPECT_EQ(d[1].label(), "type0");  // the lever is not accepted by it
  EXPECT_FALSE(d[1].door_context);

  EXPECT_DOUBLE_EQ(perception::DetectorParams{}.one_handle_type0_lead_m, lead.one_handle_type0_lead_m);  // the default
  perception::DetectorParams no_lead;
  no_lead.one_handle_type0_lead_m = 0;  // off: a Type 0 answer claims nothing
  EXPECT_TRUE(bar_accepted(det, no_lead, base));
  perception::DetectorParams longer = lead;
  longer.one_handle_type0_lead_m = 0.13;  // the lever ends 12 cm nearer than the bar: not enough
  EXPECT_TRUE(bar_accepted(det, longer, base));
  std::vector<ensemble::Decision> small = base;
  small[1].veto = "knob: 1.9 cm across < 3.0 cm";  // not classified: of no handle's size
  EXPECT_TRUE(bar_accepted(det, lead, small));
  std::vector<ensemble::Decision> far = base;
  far[1].out_of_envelope = "0.76 m high";
  EXPECT_TRUE(bar_accepted(det, lead, far));
  perception::Detection other_plane = det;
  other_plane.candidates[1].plane_index = 1;
  EXPECT_TRUE(bar_accepted(other_plane, lead, base));
  // A fragment touching the edge (the side estimator's nearest step for it, 4 cm) claims nothing.
  perception::Detection seam = det;
  seam.candidates[1] = candidate_at(0.01, 0.06, 0.05, 0.04);
  EXPECT_TRUE(bar_accepted(seam, lead, base));
  seam.candidates[1].edge_distance_m = 0.05;  // 5 cm off it, a knob's backset: it does
  EXPECT_FALSE(bar_accepted(seam, lead, base));
  // A vertical pull bar 22 cm from the edge, a thumbturn answered Type 0 at 6 cm: the bar stays.
  perception::Detection pull = det;
  pull.candidates[0] = candidate_at(0.03, 0.35, 0.07, 0.22);
  pull.candidates[1].edge_distance_m = 0.06;
  EXPECT_TRUE(bar_accepted(pull, lead, base));
}

TEST(OneHandlePerDoor, TheType0ClaimantIsTheOneThatEndsNearestTheEdge) {
  // dev3's gen_0300813: a towel bar 46.6 cm wide centred 33.5 cm from the edge (near end 10.2 cm);
  // the lever's grasp point 12.8 cm from it, the lever 18.9 cm wide (near end 3.4 cm). Beside them a
  // fitting 2 cm wide at 8 cm (near end 7 cm): its grasp point is the nearer one, but it ends
  // farther from the edge. Session 24 measured from the claimant's grasp point: the lever's, 12.8
  // cm, and the 4 cm lead lay beyond the bar's near end, and the bar was taken in 6 of 10 views.
  perception::Detection det;
  det.candidates = {candidate_at(0.466, 0.042, 0.086, 0.335) /* the bar */, candidate_at(0.02, 0.03, 0.02, 0.08) /* the fitting */};
  std::vector<ensemble::Decision> d = {decision(2, true), decision(0, true)};
  const perception::DetectorParams params;
  EXPECT_TRUE(bar_accepted(det, params, d));  // the fitting alone ends 3.2 cm nearer: < 4 cm
  det.candidates.push_back(candidate_at(0.189, 0.03, 0.054, 0.128));  // the lever: 6.8 cm nearer
  d.push_back(decision(0, true));
  scenarios::apply_one_handle_per_door(det, params, d);
  EXPECT_FALSE(d[0].is_handle());
  EXPECT_NE(d[0].veto.find("(candidate 2, near ends 3 cm against 10 cm)"), std::string::npos) << d[0].veto;
}

TEST(MissCause, TheCauseNearestToAFindWins) {
  ensemble::Decision vetoed = decision(2, false);
  vetoed.veto = "lever/bar: too small";
  ensemble::Decision far = vetoed;
  far.door_context = true;
  ensemble::Decision out = decision(0, false);
  out.out_of_envelope = "3.1 m";
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(decision(0, true))), "type 0");
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(decision(2, false))), "below margin");
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(vetoed)), "geometry");
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(far)), "door context");
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(out)), "out of envelope");
  EXPECT_STREQ(scenarios::miss_cause_name(scenarios::miss_cause_rank(decision(1, true))), "wrong type");
  EXPECT_LT(scenarios::miss_cause_rank(vetoed), scenarios::miss_cause_rank(far));
  EXPECT_LT(scenarios::miss_cause_rank(far), scenarios::miss_cause_rank(decision(1, true)));
}

TEST(HandleGeometryVeto, TheSameCheckOnADatasetsRecordedGeometry) {
  // A dataset manifest with extents, as `doorsim dataset` writes it: a solid knob, a small
  // reflective blob, a chrome knob's tall hole.
  const ManifestFolder folder("doorsim_manifest_geometry");
  const std::filesystem::path& dir = folder.dir;
  const std::string header =
      "image,split,label,scene,family,variant,view,candidate,kind,distance_m,lateral_m,yaw_deg,sensor_seed,"
      "nearest_handle_m,extent_x_m,extent_y_m,extent_z_m\n";
  std::ofstream(dir / "manifest.csv") << header << "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700\n"
                                      << "b.png,val,type0,s,f,0,0,1,specular,1.0,0,0,1,0.12,0.0150,0.0240,0.0000\n"
                                      << "c.png,test,type1,s,f,0,1,0,specular,0.7,0,0,1,0.02,0.0650,0.1470,0.0000\n";
  const ensemble::LabelledImages val = ensemble::read_split(dir, "val");
  ASSERT_EQ(val.geometry.size(), 2u);
  EXPECT_FALSE(val.geometry[0].specular);
  EXPECT_TRUE(val.geometry[1].specular);
  EXPECT_DOUBLE_EQ(val.geometry[0].extent_z_m, 0.07);
  const ensemble::HandleVeto veto = scenarios::handle_geometry_veto(perception::DetectorParams{});
  EXPECT_FALSE(veto(val.geometry[0], 1));
  EXPECT_TRUE(veto(val.geometry[1], 1));  // a blob is no knob …
  EXPECT_TRUE(veto(val.geometry[1], 2));  // … and no lever
  EXPECT_FALSE(veto(ensemble::read_split(dir, "test").geometry[0], 1));
  // A manifest from before the extents: no geometry, and no veto can apply.
  std::ofstream(dir / "manifest.csv") << header.substr(0, header.find(",extent_x_m")) << "\n"
                                      << "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01\n";
  EXPECT_TRUE(ensemble::read_split(dir, "val").geometry.empty());
  // A bad extent names the row.
  std::ofstream(dir / "manifest.csv") << header << "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,wide,0.05,0.07\n";
  try {
    ensemble::read_split(dir, "val");
    FAIL() << "accepted a bad extent";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 2"), std::string::npos) << e.what();
  }
}

// Session 24: the margins apply the checks of the detector the dataset was made with, its
// detector.yaml (here one that lets knobs 1 cm across through), and the defaults' without one.
TEST(HandleGeometryVeto, TheDatasetsDetectorFileSetsTheChecks) {
  const ManifestFolder folder("doorsim_manifest_detector");
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::remove(dir / scenarios::kDatasetDetectorFile);  // a failed run's leftover
  ensemble::CandidateGeometry knob;
  knob.extent_x_m = 0.02;  // 2 cm across: under the default knob_min_width_m, 2.5 cm
  knob.extent_y_m = 0.05;
  knob.extent_z_m = 0.06;
  EXPECT_TRUE(scenarios::dataset_geometry_veto(dir)(knob, 1));  // no detector.yaml: the defaults
  std::ofstream(dir / scenarios::kDatasetDetectorFile) << "knob_min_width_m: 0.01\n";
  EXPECT_FALSE(scenarios::dataset_geometry_veto(dir)(knob, 1));
  std::ofstream(dir / scenarios::kDatasetDetectorFile) << "knob_min_width_m: wide\n";
  EXPECT_THROW(scenarios::dataset_geometry_veto(dir), InputError);
}

// Since session 10 the manifest records each candidate's door-edge distance: the margins are
// chosen with the door-context check too, as the pipeline runs. A knob's size with no edge in
// reach, or one 55 cm away, is vetoed; 6 cm away it is not; a manifest without the column (or
// with the check off) vetoes by size alone.
TEST(HandleGeometryVeto, TheDoorContextCheckOnARecordedEdgeDistance) {
  const ManifestFolder folder("doorsim_manifest_edge");
  const std::string header =
      "image,split,label,scene,family,variant,view,candidate,kind,distance_m,lateral_m,yaw_deg,sensor_seed,"
      "nearest_handle_m,extent_x_m,extent_y_m,extent_z_m,off_grasp,hit,edge_distance_m\n";
  const ensemble::LabelledImages val = folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600\n"
                   "b.png,val,type0,s,f,0,0,1,solid,1.0,0,0,1,0.40,0.0560,0.0550,0.0700,0,towel_bar,\n"
                   "c.png,val,type0,s,f,0,0,2,solid,1.0,0,0,1,0.40,0.0560,0.0550,0.0700,0,towel_bar,0.5500\n");
  ASSERT_EQ(val.geometry.size(), 3u);
  EXPECT_TRUE(val.geometry[0].edge_recorded);
  EXPECT_DOUBLE_EQ(val.geometry[0].edge_distance_m, 0.06);
  EXPECT_TRUE(std::isnan(val.geometry[1].edge_distance_m));
  perception::DetectorParams params;
  const ensemble::HandleVeto veto = scenarios::handle_geometry_veto(params);
  EXPECT_FALSE(veto(val.geometry[0], 1));
  EXPECT_TRUE(veto(val.geometry[1], 1));
  EXPECT_TRUE(veto(val.geometry[2], 1));
  // The margins see the knob limit as the run does: a knob-sized answer 25 cm from the edge is
  // vetoed as Type 1 but not as Type 2.
  ensemble::CandidateGeometry mid = val.geometry[0];
  mid.edge_distance_m = 0.25;
  params.knob_max_edge_distance_m = 0.12;
  EXPECT_TRUE(scenarios::handle_geometry_veto(params)(mid, 1));
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[0], 1));
  params.knob_max_edge_distance_m = 0.0;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(mid, 1));
  mid.extent_x_m = 0.15;  // a lever's width: the knob limit does not apply to Type 2
  params.knob_max_edge_distance_m = 0.12;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(mid, 2));
  params.knob_max_edge_distance_m = 0.0;
  params.require_door_edge = false;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[1], 1));
  ensemble::CandidateGeometry old = val.geometry[1];
  old.edge_recorded = false;  // as read from a manifest without the column
  EXPECT_FALSE(veto(old, 1));
  // A bad edge distance names the row.
  EXPECT_THROW(folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,near\n"), InputError);
}

// Since session 17 the manifest records how far each candidate lies beyond the map's door opening:
// a knob's size 14 cm beyond it is vetoed, 4 cm inside or with no door known (empty) it is not.
TEST(HandleGeometryVeto, TheDoorOpeningCheckOnARecordedDistance) {
  const ManifestFolder folder("doorsim_manifest_opening");
  const std::string header = kManifestHeaderToOpening + "\n";
  const ensemble::LabelledImages val = folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400\n"
                   "b.png,val,type0,s,f,0,0,1,solid,1.0,0,0,1,0.40,0.0560,0.0550,0.0700,0,thermostat,0.0600,0.1400\n"
                   "c.png,val,type0,s,f,0,0,2,solid,1.0,0,0,1,0.40,0.0560,0.0550,0.0700,0,thermostat,0.0600,\n");
  ASSERT_EQ(val.geometry.size(), 3u);
  EXPECT_DOUBLE_EQ(val.geometry[0].beyond_opening_m, -0.04);
  EXPECT_TRUE(std::isnan(val.geometry[2].beyond_opening_m));
  perception::DetectorParams params;
  const ensemble::HandleVeto veto = scenarios::handle_geometry_veto(params);
  EXPECT_FALSE(veto(val.geometry[0], 1));
  EXPECT_TRUE(veto(val.geometry[1], 1));
  EXPECT_FALSE(veto(val.geometry[2], 1));
  params.door_opening_tolerance_m = 0.15;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[1], 1));
  params.door_opening_tolerance_m = 0.10;
  params.door_opening_gate = false;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[1], 1));
  EXPECT_THROW(folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,far\n"), InputError);
}

// Since session 19 the manifest records a solid candidate's outermost layer (top_width_m): with
// the thumbturn check on, a knob's size whose top is 1.8 cm across is vetoed as Type 1 (not as
// Type 2), a 4.5 cm one is not, and an empty cell (a hole, or not measured) is never.
TEST(HandleGeometryVeto, TheThumbturnCheckOnARecordedTopWidth) {
  const ManifestFolder folder("doorsim_manifest_top_width");
  const std::string header = kManifestHeaderToOpening + ",top_width_m\n";
  const ensemble::LabelledImages val = folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,0.0450\n"
                   "b.png,val,type0,s,f,0,0,1,solid,1.0,0,0,1,0.40,0.0800,0.0550,0.0460,0,deadbolt_thumbturn,0.0600,-0.0400,0.0180\n"
                   "c.png,val,type0,s,f,0,0,2,solid,1.0,0,0,1,0.40,0.0620,0.0550,0.0460,0,deadbolt_thumbturn,0.0600,-0.0400,\n");
  ASSERT_EQ(val.geometry.size(), 3u);
  EXPECT_DOUBLE_EQ(val.geometry[1].top_width_m, 0.018);
  EXPECT_TRUE(std::isnan(val.geometry[2].top_width_m));
  perception::DetectorParams params;
  params.knob_top_min_width_m = 0.025;
  const ensemble::HandleVeto veto = scenarios::handle_geometry_veto(params);
  EXPECT_FALSE(veto(val.geometry[0], 1));
  EXPECT_TRUE(veto(val.geometry[1], 1));
  EXPECT_FALSE(veto(val.geometry[1], 2));
  EXPECT_FALSE(veto(val.geometry[2], 1));
  params.knob_top_min_width_m = 0.0;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[1], 1));
  EXPECT_THROW(folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,wide\n"), InputError);
}

// Since session 22 the manifest records each candidate's door plane (`plane`): read_split gives
// each image the door it competes for in its view (scene, variant, view and plane), for
// one_handle_margins; a plane that is no index is an input error.
TEST(HandleGeometryVeto, TheDoorEachCandidateCompetesFor) {
  const ManifestFolder folder("doorsim_manifest_plane");
  const std::string header = kManifestHeaderToOpening + ",top_width_m,plane\n";
  const ensemble::LabelledImages val = folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,0.0450,0\n"
                   "b.png,val,type0,s,f,0,0,1,solid,1.0,0,0,1,0.40,0.4000,0.0550,0.0460,0,towel_bar,0.2800,-0.0400,0.0300,0\n"
                   "c.png,val,type0,s,f,0,0,2,solid,1.0,0,0,1,0.40,0.4000,0.0550,0.0460,0,towel_bar,,-0.0400,0.0300,1\n"
                   "d.png,val,type1,s,f,0,1,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,0.0450,0\n");
  ASSERT_EQ(val.doors.size(), 4u);
  EXPECT_EQ(val.doors[0], val.doors[1]);  // one view, one plane
  EXPECT_NE(val.doors[1], val.doors[2]);  // another plane
  EXPECT_NE(val.doors[0], val.doors[3]);  // another view
  EXPECT_THROW(folder.read_val(header + "a.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,0.0450,door\n"), InputError);
}

// Since session 23 the manifest records a hole's returns in front of the door (`glint_px`): with
// knob_hole_min_glint_px set, a knob's answer on a hole without them is vetoed; a blank (a solid
// candidate) is never, and a value that is no count is an input error.
TEST(HandleGeometryVeto, TheGlintCheckOnARecordedHole) {
  const ManifestFolder folder("doorsim_manifest_glint");
  const std::string header = kManifestHeaderToOpening + ",top_width_m,plane,glint_px\n";
  const ensemble::LabelledImages val = folder.read_val(header + "a.png,val,type1,s,f,0,0,0,specular,1.0,0,0,1,0.01,0.0800,0.1100,0.0000,0,knob,0.0600,-0.0400,,0,3\n"
                   "b.png,val,type0,s,f,0,0,1,specular,1.0,0,0,1,0.40,0.0650,0.0950,0.0000,0,card_reader,0.0600,-0.0400,,0,0\n"
                   "c.png,val,type1,s,f,0,0,2,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600,-0.0400,0.0450,0,\n");
  ASSERT_EQ(val.geometry.size(), 3u);
  EXPECT_EQ(val.geometry[0].glint_px, 3);
  EXPECT_EQ(val.geometry[1].glint_px, 0);
  EXPECT_EQ(val.geometry[2].glint_px, -1);
  perception::DetectorParams params;
  EXPECT_FALSE(scenarios::handle_geometry_veto(params)(val.geometry[1], 1));  // off by default
  params.knob_hole_min_glint_px = 1;
  const ensemble::HandleVeto veto = scenarios::handle_geometry_veto(params);
  EXPECT_FALSE(veto(val.geometry[0], 1));
  EXPECT_TRUE(veto(val.geometry[1], 1));
  EXPECT_FALSE(veto(val.geometry[2], 1));
  EXPECT_THROW(folder.read_val(header + "a.png,val,type1,s,f,0,0,0,specular,1.0,0,0,1,0.01,0.0800,0.1100,0.0000,0,knob,0.0600,-0.0400,,0,-2\n"), InputError);
}

// `doorsim classify` with an ensemble that takes the candidates' sizes finds each image's size
// where doorsim wrote the image: the candidates.json of a detect folder, a dataset's manifest.
TEST(CandidateSizes, FoundBesideTheImageOrInItsDatasetManifest) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_candidate_sizes";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "detect");
  std::filesystem::create_directories(dir / "data" / "val" / "type1");
  std::ofstream(dir / "detect" / "candidates.json")
      << R"({"candidates": [{"kind": "specular", "extent_m": [0.06, 0.12, 0.0], "shadow_image": "shadow_00.png"},
                            {"kind": "solid", "extent_m": [0.14, 0.02, 0.07], "shadow_image": "shadow_01.png"}]})";
  std::ofstream(dir / "data" / "manifest.csv")
      << "image,split,label,scene,family,variant,view,candidate,kind,distance_m,lateral_m,yaw_deg,sensor_seed,"
         "nearest_handle_m,extent_x_m,extent_y_m,extent_z_m,off_grasp,hit,edge_distance_m\n"
      << "val/type1/k.png,val,type1,s,f,0,0,0,solid,1.0,0,0,1,0.01,0.0560,0.0550,0.0700,0,knob,0.0600\n";
  const cv::Mat sizes = scenarios::candidate_sizes(
      {(dir / "detect" / "shadow_01.png").string(), (dir / "data" / "val" / "type1" / "k.png").string(),
       (dir / "detect" / "shadow_00.png").string()});
  ASSERT_EQ(sizes.rows, 3);
  EXPECT_FLOAT_EQ(sizes.at<float>(0, 0), -1.0f);  // solid
  EXPECT_FLOAT_EQ(sizes.at<float>(0, 1), 1.4f);   // 14 cm wide, in tenths of a metre
  EXPECT_FLOAT_EQ(sizes.at<float>(1, 3), 0.7f);   // the manifest's 7 cm deep knob
  EXPECT_FLOAT_EQ(sizes.at<float>(2, 0), 1.0f);   // a hole
  EXPECT_FLOAT_EQ(sizes.at<float>(2, 2), 1.2f);
  // An image doorsim did not write: an input error naming it.
  try {
    scenarios::candidate_sizes({(dir / "elsewhere.png").string()});
    FAIL() << "found a size for an image with none";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elsewhere.png"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A candidate of no handle's size (the detector marks it and makes no images) is answered Type 0
// with the reason and never reaches the ensemble; the others are classified as before.
TEST(ClassifyCandidates, CandidatesOfNoHandlesSizeAreAnsweredType0Unclassified) {
  const ensemble::StackedEnsemble model = doorsim::testing::synthetic_ensemble();
  const ensemble::LabelledSet images = doorsim::testing::synthetic_images(6, 9);
  perception::Detection det;
  for (int i = 0; i < 6; ++i) {
    perception::Candidate c = candidate(0.15, 0.03, 0.07);  // a lever's size: plausible as Type 2
    c.shadow_image = images.images[i];
    det.candidates.push_back(c);
  }
  det.candidates[2].implausible = "knob: too small; lever/bar: too small";
  det.candidates[2].shadow_image = cv::Mat();
  const std::vector<ensemble::Decision> all = model.classify(images.images);
  const std::vector<ensemble::Decision> d = scenarios::classify_candidates(model, det, perception::DetectorParams{});
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[2].label(), "type0");
  EXPECT_FALSE(d[2].is_handle());
  EXPECT_EQ(d[2].veto, "knob: too small; lever/bar: too small");
  for (int i : {0, 1, 3, 4, 5}) {
    EXPECT_EQ(d[i].type, all[i].type) << i;
    EXPECT_EQ(d[i].outputs, all[i].outputs) << i << ": the others' answers do not depend on the one left out";
  }
}
