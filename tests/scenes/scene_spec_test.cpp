#include <gtest/gtest.h>

#include <set>

#include "doorsim/core/input_error.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenes {
namespace {

const char* kMinimal = R"(
family: test
door: {width: 0.9, hinge_side: left}
fixtures:
  - {kind: lever, material: chrome}
)";

std::string error_of(const std::string& yaml) {
  try {
    build_scene(parse_scene_spec(yaml, "bad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneSpec, MinimalSpecGetsDefaults) {
  const SceneBuild b = build_scene(parse_scene_spec(kMinimal, "min.yaml"));
  ASSERT_EQ(b.truth.handles.size(), 1u);
  const HandleTruth& h = b.truth.handles[0];
  EXPECT_EQ(h.type, 2);
  EXPECT_EQ(h.material, Material::kChrome);
  // Hinge on the robot's left (-y): the latch and the handle are on the right (+y).
  EXPECT_EQ(h.side, Side::kRight);
  EXPECT_GT(h.p_WG.y(), 0.2);
  EXPECT_NEAR(h.p_WG.z(), 1.0, 1e-9);
  // Grasp point about 6 cm in front of the door face (face at x = -recess).
  EXPECT_NEAR(h.p_WG.x() - (-0.02), 0.06, 1e-9);
  // Lever points towards the hinge.
  EXPECT_LT(h.axis_W.y(), -0.99);
}

TEST(SceneSpec, HingeRightMirrorsTheHandle) {
  const SceneBuild b = build_scene(parse_scene_spec(
      "family: t\ndoor: {hinge_side: right}\nfixtures: [{kind: knob}]\n", "t.yaml"));
  ASSERT_EQ(b.truth.handles.size(), 1u);
  EXPECT_EQ(b.truth.handles[0].side, Side::kLeft);
  EXPECT_LT(b.truth.handles[0].p_WG.y(), -0.2);
  EXPECT_EQ(b.truth.handles[0].type, 1);
}

TEST(SceneSpec, AjarDoorCarriesItsHandle) {
  const SceneBuild closed = build_scene(parse_scene_spec(kMinimal, "a.yaml"));
  const std::string ajar = std::string(kMinimal).replace(std::string(kMinimal).find("hinge_side: left"),
                                                         16, "hinge_side: left, ajar_deg: 30");
  const SceneBuild open = build_scene(parse_scene_spec(ajar, "b.yaml"));
  const Eigen::Vector3d hinge = closed.truth.door.X_WD.translation();
  // Rotating about the hinge keeps the distance to it and moves the handle away from the robot.
  EXPECT_NEAR((open.truth.handles[0].p_WG - hinge).norm(), (closed.truth.handles[0].p_WG - hinge).norm(), 1e-9);
  EXPECT_LT(open.truth.handles[0].p_WG.x(), closed.truth.handles[0].p_WG.x() - 0.2);
  EXPECT_NEAR(open.truth.door.normal_W.dot(Eigen::Vector3d::UnitX()), std::cos(30 * M_PI / 180), 1e-9);
}

TEST(SceneSpec, BadSpecsNameFileAndKey) {
  std::string e = error_of("family: t\ndoor: {}\nfixtures: [{kind: doorknob}]\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("fixtures[0].kind"), std::string::npos) << e;
  EXPECT_NE(e.find("doorknob"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {width: -0.9}\n");
  EXPECT_NE(e.find("door.width"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {}\nfixtures: [{kind: knob, knob_diameter: -0.05}]\n");
  EXPECT_NE(e.find("fixtures[0].knob_diameter"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {width: 0.8}\nfixtures: [{kind: lever, backset: 0.9}]\n");
  EXPECT_NE(e.find("fixtures[0].backset"), std::string::npos) << e;
  EXPECT_NE(e.find("off the door"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {}\nfixtures: [{kind: lever, height: 1.5}]\n");
  EXPECT_NE(e.find("fixtures[0].height"), std::string::npos) << e;

  e = error_of("family: t\nfixtures: [{kind: knob}]\n");  // no door
  EXPECT_NE(e.find("fixtures[0].mount"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {}\nfixtures: [{kind: light_switch, mount: wall, y: 0.3}]\n");
  EXPECT_NE(e.find("fixtures[0].y"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps the door opening"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {colour: red}\n");
  EXPECT_NE(e.find("door.colour"), std::string::npos) << e;

  e = error_of("door: {}\n");
  EXPECT_NE(e.find("family"), std::string::npos) << e;

  e = error_of("family: t\ndoor: {}\nfixtures: [{kind: knob, hand: left}]\n");
  EXPECT_NE(e.find("fixtures[0].hand"), std::string::npos) << e;

  e = error_of("family: [t\n");
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
  EXPECT_THROW(load_scene_spec("/nonexistent/spec.yaml"), InputError);
  EXPECT_THROW(load_catalog_scene("no_such_scene"), InputError);
}

TEST(Catalog, SizeAndCoverage) {
  const auto names = catalog_names();
  EXPECT_GE(names.size(), 40u);
  std::set<std::pair<std::string, Material>> handle_combos;
  std::set<std::string> kinds_seen;
  std::set<std::string> families;
  int without_handles = 0;
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    const SceneSpec spec = load_catalog_scene(name);
    EXPECT_FALSE(spec.description.empty());
    const SceneBuild b = build_scene(spec);
    families.insert(spec.family);
    if (b.truth.handles.empty()) ++without_handles;
    for (const auto& h : b.truth.handles) handle_combos.insert({h.kind, h.material});
    for (const auto& f : b.truth.fixtures) kinds_seen.insert(f.kind);
  }
  EXPECT_GE(without_handles, 10);
  EXPECT_GE(families.size(), 8u);
  for (const char* kind : {"knob", "lever", "pull_bar"}) {
    for (int m = 0; m < 4; ++m) {
      EXPECT_TRUE(handle_combos.count({kind, static_cast<Material>(m)}))
          << kind << " x " << to_string(static_cast<Material>(m)) << " missing from the catalog";
    }
  }
  // Every original kind is in the catalogue. The kinds added since (fixture_kinds_test.cpp) are
  // not: the default dataset is drawn from the catalogue and must not change.
  for (const char* k : {"knob", "lever", "pull_bar", "deadbolt_thumbturn", "key_cylinder", "light_switch",
                        "card_reader", "sign", "push_plate", "kick_plate", "hinge", "door_stop", "coat_hook"}) {
    EXPECT_TRUE(kinds_seen.count(k)) << k << " unused";
  }
}

TEST(Catalog, GraspPointsLieOnTheirHandleGeometry) {
  for (const auto& name : catalog_names()) {
    SCOPED_TRACE(name);
    const SceneBuild b = build_scene(load_catalog_scene(name));
    for (const auto& h : b.truth.handles) {
      bool inside = false;
      for (const auto& g : b.geoms) {
        if (g.fixture_index == h.fixture_index && contains_point(g, h.p_WG, 1e-6)) inside = true;
      }
      EXPECT_TRUE(inside) << h.name;
      EXPECT_GE(h.p_WG.z(), 0.85);
      EXPECT_LE(h.p_WG.z(), 1.10);
      // In front of the door face.
      const Eigen::Vector3d p_DG = b.truth.door.X_WD.inverse() * h.p_WG;
      EXPECT_GT(p_DG.x(), 0.03);
      EXPECT_LT(p_DG.x(), 0.09);
    }
  }
}

TEST(Mjcf, HasOffscreenSizeAndEveryGeom) {
  const SceneBuild b = build_scene(parse_scene_spec(kMinimal, "m.yaml"));
  const std::string xml = to_mjcf(b, {320, 240});
  EXPECT_NE(xml.find("offwidth=\"320\" offheight=\"240\""), std::string::npos);
  for (const auto& g : b.geoms) EXPECT_NE(xml.find("name=\"" + g.name + "\""), std::string::npos) << g.name;
  EXPECT_NE(xml.find("offsamples=\"0\""), std::string::npos);
}

TEST(Geometry, ContainsPointPerShape) {
  GeomSpec g;
  g.shape = GeomShape::kCapsule;
  g.size = {0.01, 0.05, 0};
  EXPECT_TRUE(contains_point(g, {0, 0, 0.059}));
  EXPECT_FALSE(contains_point(g, {0, 0, 0.061}));
  g.shape = GeomShape::kCylinder;
  EXPECT_FALSE(contains_point(g, {0, 0, 0.055}));
  EXPECT_TRUE(contains_point(g, {0.007, 0.007, 0.0}));
  g.shape = GeomShape::kEllipsoid;
  g.size = {0.02, 0.03, 0.04};
  EXPECT_TRUE(contains_point(g, {0, 0, 0.039}));
  EXPECT_FALSE(contains_point(g, {0.021, 0, 0}));
  const Eigen::Vector3d h = aabb_half_extents(g);
  EXPECT_NEAR(h.x(), 0.02, 1e-12);
  EXPECT_NEAR(h.z(), 0.04, 1e-12);
}

}  // namespace
}  // namespace doorsim::scenes
