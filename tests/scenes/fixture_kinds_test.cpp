// The fixture library: every kind builds with its defaults on each of its mounts, carries the
// class and thesis type it is specified with, and the original kinds' scenes are unchanged.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <set>

#include "doorsim/core/input_error.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenes {
namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// MJCF text plus every geom's name and label value: what a catalogue scene renders as.
std::string scene_text(const std::string& name) {
  const SceneBuild b = build_scene(load_catalog_scene(name));
  std::string t = to_mjcf(b, {640, 480});
  for (const auto& g : b.truth.geoms) t += g.name + " " + std::to_string(static_cast<int>(g.cls)) + "\n";
  return t;
}

// Golden hashes computed with the code before the fixture kinds were split into families and
// extended (commit d32ac27): the catalogue, and with it the trained default ensemble, must not
// move by a byte.
TEST(FixtureKinds, OriginalKindsGeometryUnchanged) {
  const SceneBuild b = build_scene(load_catalog_scene("oak_lever_matte"));
  EXPECT_EQ(fnv1a(to_mjcf(b, {640, 480})), 0x8af0aff8edd84d6eull);
  std::string all;
  const auto names = catalog_names();
  ASSERT_EQ(names.size(), 43u);
  for (const auto& n : names) all += scene_text(n);
  EXPECT_EQ(fnv1a(all), 0x2d6b24e144677f93ull);
}

struct Expected {
  SemanticClass cls;
  int type;
};

// The specified class and thesis type of every kind.
const std::map<std::string, Expected>& expected() {
  using C = SemanticClass;
  static const std::map<std::string, Expected> e = {
      {"knob", {C::kKnob, 1}},
      {"lever", {C::kLever, 2}},
      {"pull_bar", {C::kPullBar, 2}},
      {"lever_return", {C::kLever, 2}},
      {"lever_plate", {C::kLever, 2}},
      {"knob_plate", {C::kKnob, 1}},
      {"knob_ball", {C::kKnob, 1}},
      {"knob_egg", {C::kKnob, 1}},
      {"knob_disc", {C::kKnob, 1}},
      {"d_pull", {C::kPullBar, 2}},
      {"deadbolt_thumbturn", {C::kDeadboltThumbturn, 0}},
      {"key_cylinder", {C::kKeyCylinder, 0}},
      {"light_switch", {C::kLightSwitch, 0}},
      {"card_reader", {C::kCardReader, 0}},
      {"sign", {C::kSign, 0}},
      {"push_plate", {C::kPushPlate, 0}},
      {"kick_plate", {C::kKickPlate, 0}},
      {"hinge", {C::kHinge, 0}},
      {"door_stop", {C::kDoorStop, 0}},
      {"coat_hook", {C::kCoatHook, 0}},
      {"handrail", {C::kHandrail, 0}},
      {"towel_bar", {C::kTowelBar, 0}},
      {"fire_alarm_pull", {C::kFireAlarmPull, 0}},
      {"thermostat", {C::kThermostat, 0}},
      {"outlet", {C::kOutlet, 0}},
      {"sanitizer_dispenser", {C::kSanitizerDispenser, 0}},
      {"mail_slot", {C::kMailSlot, 0}},
      {"door_number_plaque", {C::kDoorNumberPlaque, 0}},
      {"desk", {C::kDesk, 0}},
      {"table", {C::kTable, 0}},
      {"chair", {C::kChair, 0}},
      {"shelf", {C::kShelf, 0}},
      {"cabinet", {C::kCabinet, 0}},
      {"radiator", {C::kRadiator, 0}},
      {"pipe", {C::kPipe, 0}},
      {"bin", {C::kBin, 0}},
      {"box", {C::kBox, 0}},
      {"plant", {C::kPlant, 0}},
  };
  return e;
}

// The classes a kind's parts may carry besides the kind's own.
std::set<SemanticClass> part_classes(const std::string& kind) {
  if (kind == "lever_plate" || kind == "knob_plate") return {SemanticClass::kBackplate};
  if (kind == "cabinet") return {SemanticClass::kCabinetHandle};
  if (kind == "desk") return {SemanticClass::kMonitor, SemanticClass::kKeyboard};
  return {};
}

// A minimal scene holding one fixture of `kind` with its defaults on `mount`: a 0.7 m door
// (the narrowest allowed) in a 4 m wall; wall and floor fixtures clear of the opening.
std::string minimal_spec(const std::string& kind, Mount mount) {
  std::string f = "{kind: " + kind + ", mount: " + to_string(mount);
  if (mount == Mount::kWall) f += ", y: 1.2";
  if (mount == Mount::kFloor) f += ", y: 1.25, x: 0.05";
  return "family: t\nwall: {width: 4.0}\ndoor: {width: 0.7, hinge_side: left}\nfixtures:\n  - " + f + "}\n";
}

std::string error_of(const std::string& yaml) {
  try {
    build_scene(parse_scene_spec(yaml, "bad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FixtureKinds, EveryKindIsSpecified) {
  EXPECT_EQ(fixture_kinds().size(), expected().size());
  for (const auto& k : fixture_kinds()) {
    SCOPED_TRACE(k.name);
    ASSERT_TRUE(expected().count(k.name));
    EXPECT_EQ(k.cls, expected().at(k.name).cls);
    EXPECT_EQ(thesis_type(k.cls), expected().at(k.name).type);
    EXPECT_EQ(is_handle_kind(k.name), expected().at(k.name).type != 0);
    EXPECT_NE(k.build, nullptr);
    EXPECT_FALSE(k.mounts.empty());
    for (const auto& p : k.params) EXPECT_TRUE(p.lo <= p.fallback && p.fallback <= p.hi) << p.name;
    const int v = static_cast<int>(k.cls);
    if (k.mounts.front() == Mount::kFloor || v >= 40) {
      EXPECT_TRUE(is_clutter(k.cls));
      EXPECT_FALSE(is_look_alike(k.cls));
    }
    if (thesis_type(k.cls) == 0) {
      EXPECT_TRUE(is_distractor(k.cls));
    }
  }
  EXPECT_FALSE(is_handle_kind("handrail"));
  EXPECT_FALSE(is_handle_kind("cabinet"));
  EXPECT_FALSE(is_handle_kind("no_such_kind"));
}

TEST(FixtureKinds, EveryKindBuildsWithDefaultsOnEachMount) {
  for (const auto& k : fixture_kinds()) {
    for (Mount mount : k.mounts) {
      SCOPED_TRACE(k.name + " on " + to_string(mount));
      SceneBuild b;
      ASSERT_NO_THROW(b = build_scene(parse_scene_spec(minimal_spec(k.name, mount), "min.yaml")));
      ASSERT_EQ(b.truth.fixtures.size(), 1u);
      EXPECT_EQ(b.truth.fixtures[0].cls, k.cls);
      EXPECT_EQ(b.truth.fixtures[0].mount, mount);
      std::set<SemanticClass> seen;
      int parts = 0;
      for (std::size_t i = 0; i < b.geoms.size(); ++i) {
        const GeomSpec& g = b.geoms[i];
        if (g.fixture_index != 0) continue;
        ++parts;
        seen.insert(g.cls);
        EXPECT_EQ(b.truth.geoms[i].cls, g.cls);
        EXPECT_TRUE(g.cls == k.cls || part_classes(k.name).count(g.cls)) << g.name << " " << to_string(g.cls);
        // No degenerate primitive: every size MuJoCo reads for the shape is positive.
        const int n = g.shape == GeomShape::kSphere ? 1 : (g.shape == GeomShape::kBox || g.shape == GeomShape::kEllipsoid ? 3 : 2);
        EXPECT_GT(g.size.head(n).minCoeff(), 0.0) << g.name;
      }
      EXPECT_GT(parts, 0);
      EXPECT_TRUE(seen.count(k.cls));
      for (SemanticClass c : part_classes(k.name)) EXPECT_TRUE(seen.count(c)) << to_string(c);

      if (!is_handle_kind(k.name)) {
        EXPECT_TRUE(b.truth.handles.empty());
        continue;
      }
      ASSERT_EQ(b.truth.handles.size(), 1u);
      const HandleTruth& h = b.truth.handles[0];
      EXPECT_EQ(h.type, expected().at(k.name).type);
      EXPECT_EQ(h.kind, k.name);
      EXPECT_GE(h.p_WG.z(), 0.85);
      EXPECT_LE(h.p_WG.z(), 1.10);
      // The grasp point is in front of the door, on the handle (not its backplate).
      const Eigen::Vector3d p_DG = b.truth.door.X_WD.inverse() * h.p_WG;
      EXPECT_GT(p_DG.x(), 0.03);
      EXPECT_LT(p_DG.x(), 0.10);
      bool on_handle = false;
      for (const auto& g : b.geoms) {
        if (g.fixture_index == 0 && contains_point(g, h.p_WG)) {
          EXPECT_TRUE(is_handle(g.cls)) << g.name;
          on_handle = true;
        }
      }
      EXPECT_TRUE(on_handle);
      EXPECT_NEAR(h.axis_W.norm(), 1.0, 1e-9);
    }
  }
}

TEST(FixtureKinds, BackplatesCarryTheirOwnClass) {
  for (const char* kind : {"lever_plate", "knob_plate"}) {
    SCOPED_TRACE(kind);
    const SceneBuild b = build_scene(parse_scene_spec(minimal_spec(kind, Mount::kDoor), "p.yaml"));
    std::map<std::string, SemanticClass> by_part;
    for (const auto& g : b.geoms) {
      if (g.fixture_index == 0) by_part[g.name.substr(std::string("f0_").size() + std::string(kind).size() + 1)] = g.cls;
    }
    EXPECT_EQ(by_part.at("plate"), SemanticClass::kBackplate);
    EXPECT_EQ(by_part.at("keyhole"), SemanticClass::kBackplate);
    EXPECT_EQ(by_part.at("keyhole_slot"), SemanticClass::kBackplate);
    EXPECT_EQ(by_part.at("neck"), find_fixture_kind(kind)->cls);
    EXPECT_EQ(thesis_type(SemanticClass::kBackplate), 0);
    EXPECT_TRUE(is_look_alike(SemanticClass::kBackplate));
  }
  // The plate is tall and narrow, the keyhole 7–9 cm below the spindle (the fixture's origin).
  const SceneBuild b = build_scene(parse_scene_spec(minimal_spec("lever_plate", Mount::kDoor), "p.yaml"));
  const Eigen::Vector3d p_WF = b.truth.fixtures[0].X_WF.translation();
  for (const auto& g : b.geoms) {
    if (g.name == "f0_lever_plate_plate") {
      const Eigen::Vector3d h = aabb_half_extents(g);
      EXPECT_GE(2 * h.y(), 0.04 - 1e-9);
      EXPECT_LE(2 * h.y(), 0.06 + 1e-9);
      EXPECT_GE(2 * h.z(), 0.18 - 1e-9);
      EXPECT_LE(2 * h.z(), 0.28 + 1e-9);
    }
    if (g.name == "f0_lever_plate_keyhole") {
      const double below = p_WF.z() - g.X_WG.translation().z();
      EXPECT_GE(below, 0.07);
      EXPECT_LE(below, 0.09);
    }
  }
}

TEST(FixtureKinds, CabinetHandlesAreNotDoorHandles) {
  for (double h : {0.9, 2.0}) {
    SCOPED_TRACE(h);
    const std::string yaml = "family: t\nwall: {width: 4.0}\ndoor: {}\nfixtures:\n"
                             "  - {kind: cabinet, y: 1.3, cabinet_height: " + std::to_string(h) + "}\n";
    const SceneBuild b = build_scene(parse_scene_spec(yaml, "c.yaml"));
    EXPECT_TRUE(b.truth.handles.empty());
    int handle_parts = 0;
    for (const auto& g : b.geoms) {
      if (g.cls != SemanticClass::kCabinetHandle) continue;
      ++handle_parts;
      // In the detector's height band, where a door handle would be.
      EXPECT_GT(g.X_WG.translation().z(), 0.7);
      EXPECT_LT(g.X_WG.translation().z(), 1.1);
    }
    EXPECT_EQ(handle_parts, 6);  // two pulls, a bar and two posts each
  }
  EXPECT_EQ(thesis_type(SemanticClass::kCabinetHandle), 0);
  EXPECT_FALSE(is_handle(SemanticClass::kCabinetHandle));
  EXPECT_TRUE(is_clutter(SemanticClass::kCabinetHandle));
  EXPECT_TRUE(is_distractor(SemanticClass::kCabinetHandle));
}

TEST(FixtureKinds, FloorMountPlacesOnTheFloorInFrontOfTheWall) {
  const SceneBuild b = build_scene(parse_scene_spec(
      "family: t\nwall: {width: 4.0}\ndoor: {}\nfixtures:\n  - {kind: desk, mount: floor, y: 1.3, x: 0.2}\n", "d.yaml"));
  const FixtureTruth& ft = b.truth.fixtures[0];
  EXPECT_EQ(ft.mount, Mount::kFloor);
  EXPECT_LT((ft.X_WF.translation() - Eigen::Vector3d(0.2, 1.3, 0.0)).norm(), 1e-12);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  double top = 0.0;
  for (const auto& g : b.geoms) {
    if (g.fixture_index != 0) continue;
    const Eigen::Vector3d e = aabb_half_extents(g);
    lo = lo.cwiseMin(g.X_WG.translation() - e);
    hi = hi.cwiseMax(g.X_WG.translation() + e);
    if (g.name == "f0_desk_top") top = g.X_WG.translation().z() + e.z();
  }
  EXPECT_NEAR(lo.x(), 0.2, 1e-9);   // its back x off the wall
  EXPECT_NEAR(lo.z(), 0.0, 1e-9);   // standing on the floor
  EXPECT_NEAR(lo.y() + hi.y(), 2 * 1.3, 1e-9);  // centred on y
  EXPECT_NEAR(top, 0.74, 1e-9);
  // The monitor reaches into the detector's 0.70–1.10 m band.
  EXPECT_GT(hi.z(), 1.0);
  // `mount: floor` is the default for floor kinds.
  EXPECT_EQ(parse_scene_spec("family: t\ndoor: {}\nfixtures: [{kind: bin, y: 1.0}]\n", "b.yaml").fixtures[0].mount,
            Mount::kFloor);
}

TEST(FixtureKinds, FloorMountErrorsNameFileAndKey) {
  const std::string head = "family: t\nwall: {width: 4.0}\ndoor: {width: 0.9}\nfixtures:\n  - ";
  std::string e = error_of(head + "{kind: desk, y: 1.3, height: 0.7}\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("fixtures[0].height"), std::string::npos) << e;

  e = error_of(head + "{kind: desk, y: 1.3, backset: 0.1}\n");
  EXPECT_NE(e.find("fixtures[0].backset"), std::string::npos) << e;

  e = error_of(head + "{kind: desk}\n");  // y is required
  EXPECT_NE(e.find("fixtures[0].y"), std::string::npos) << e;

  // In front of the opening: |y| must clear the opening and casing (0.453 + 0.07 m) ...
  e = error_of(head + "{kind: box, y: 0.6, width: 0.4}\n");
  EXPECT_NE(e.find("fixtures[0].y"), std::string::npos) << e;
  EXPECT_NE(e.find("in front of the door opening"), std::string::npos) << e;
  EXPECT_EQ(error_of(head + "{kind: box, y: 0.75, width: 0.4}\n"), "");
  // ... unless it stands 1 m or more off the wall.
  EXPECT_EQ(error_of(head + "{kind: box, y: 0.0, x: 1.0}\n"), "");
  e = error_of(head + "{kind: box, y: 0.0, x: 0.99}\n");
  EXPECT_NE(e.find("fixtures[0].y"), std::string::npos) << e;

  // Off the wall's width (the wall spans |y| <= 2).
  e = error_of(head + "{kind: desk, y: 1.6, width: 1.2}\n");
  EXPECT_NE(e.find("fixtures[0].y"), std::string::npos) << e;
  EXPECT_NE(e.find("wall's width"), std::string::npos) << e;

  e = error_of(head + "{kind: desk, y: 1.3, x: 1.6}\n");  // x is 0–1.5
  EXPECT_NE(e.find("fixtures[0].x"), std::string::npos) << e;

  e = error_of("family: t\nfloor: {depth: 1.0}\nfixtures: [{kind: table, y: 0, x: 0.5}]\n");
  EXPECT_NE(e.find("fixtures[0].x"), std::string::npos) << e;
  EXPECT_NE(e.find("off the floor"), std::string::npos) << e;

  e = error_of(head + "{kind: light_switch, mount: wall, y: 1.0, x: 0.2}\n");  // x is for floor mounts
  EXPECT_NE(e.find("fixtures[0].x"), std::string::npos) << e;

  e = error_of(head + "{kind: desk, mount: wall, y: 1.3}\n");  // not a mount desks have
  EXPECT_NE(e.find("fixtures[0].mount"), std::string::npos) << e;
}

TEST(SemanticClasses, NamesValuesAndGroups) {
  std::set<std::string> names;
  std::set<int> values;
  for (SemanticClass c : all_semantic_classes()) {
    EXPECT_TRUE(names.insert(to_string(c)).second) << to_string(c);
    EXPECT_TRUE(values.insert(static_cast<int>(c)).second);
    EXPECT_NE(to_string(c), "unknown");
    EXPECT_EQ(semantic_class_from_string(to_string(c)), c);
    const int v = static_cast<int>(c);
    EXPECT_EQ(is_handle(c), v >= 10 && v <= 12);
    EXPECT_EQ(is_distractor(c), v >= 20);
    EXPECT_EQ(is_look_alike(c), v >= 20 && v < 40);
    EXPECT_EQ(is_clutter(c), v >= 40);
    if (v >= 20) {
      EXPECT_EQ(thesis_type(c), 0);
    }
  }
  for (const auto& k : fixture_kinds()) EXPECT_TRUE(values.count(static_cast<int>(k.cls))) << k.name;
  EXPECT_FALSE(semantic_class_from_string("doorknob"));
  // The original label values stay.
  EXPECT_EQ(static_cast<int>(SemanticClass::kKnob), 10);
  EXPECT_EQ(static_cast<int>(SemanticClass::kPullBar), 12);
  EXPECT_EQ(static_cast<int>(SemanticClass::kCoatHook), 29);
  EXPECT_EQ(static_cast<int>(SemanticClass::kBackplate), 30);
  EXPECT_EQ(static_cast<int>(SemanticClass::kCabinetHandle), 47);
}

TEST(FixtureKinds, LeversOfEveryShapePointToTheHinge) {
  for (const char* kind : {"lever", "lever_return", "lever_plate"}) {
    SCOPED_TRACE(kind);
    const SceneBuild b = build_scene(parse_scene_spec(minimal_spec(kind, Mount::kDoor), "l.yaml"));
    EXPECT_LT(b.truth.handles[0].axis_W.y(), -0.99);  // hinge on the left (-y)
  }
  // The return turns back towards the door: its near end is closer to the door than the bar.
  const SceneBuild b = build_scene(parse_scene_spec(minimal_spec("lever_return", Mount::kDoor), "l.yaml"));
  double bar_x = 0, return_x = 0;
  for (const auto& g : b.geoms) {
    if (g.name == "f0_lever_return_bar") bar_x = g.X_WG.translation().x();
    if (g.name == "f0_lever_return_return") return_x = g.X_WG.translation().x();
  }
  EXPECT_LT(return_x, bar_x - 0.01);
}

}  // namespace
}  // namespace doorsim::scenes
