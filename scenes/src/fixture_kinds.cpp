#include "doorsim/scenes/fixture_kinds.h"

#include <cmath>
#include <limits>

namespace doorsim::scenes {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Rotations taking a primitive's local z axis onto F's x (out of the surface), y or z.
Eigen::Matrix3d z_to_x() { return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d z_to_y() { return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(); }

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

LocalGeom box(const std::string& part, double depth, double width, double height, double x0,
              double y = 0.0, double z = 0.0) {
  // A box standing on the surface from x = x0 to x0 + depth.
  return {part, GeomShape::kBox, Eigen::Vector3d(depth / 2, width / 2, height / 2),
          pose({x0 + depth / 2, y, z})};
}

LocalGeom disc(const std::string& part, double diameter, double length, double x0, double y = 0.0,
               double z = 0.0) {
  // A cylinder along x from x0 to x0 + length (roses, necks, escutcheons).
  return {part, GeomShape::kCylinder, Eigen::Vector3d(diameter / 2, length / 2, 0),
          pose({x0 + length / 2, y, z}, z_to_x())};
}

double p(const FixtureSpec& f, const char* name) { return f.params.at(name); }

FixtureGeometry knob(const FixtureSpec& f) {
  FixtureGeometry g;
  const double rt = p(f, "rose_thickness"), nl = p(f, "neck_length"), kl = p(f, "knob_length");
  g.geoms.push_back(disc("rose", p(f, "rose_diameter"), rt, 0.0));
  g.geoms.push_back(disc("neck", p(f, "neck_diameter"), nl + 0.004, rt - 0.002));
  const double kr = p(f, "knob_diameter") / 2;
  g.geoms.push_back({"knob", GeomShape::kEllipsoid, Eigen::Vector3d(kl / 2, kr, kr),
                     pose({rt + nl + kl / 2, 0, 0})});
  g.p_FG = Eigen::Vector3d(rt + nl + kl / 2, 0, 0);
  g.axis_F = Eigen::Vector3d::UnitX();
  return g;
}

FixtureGeometry lever(const FixtureSpec& f) {
  FixtureGeometry g;
  const double rt = p(f, "rose_thickness"), standoff = p(f, "standoff");
  const double len = p(f, "length"), r = p(f, "diameter") / 2;
  const double hand = f.hand >= 0 ? 1.0 : -1.0;
  g.geoms.push_back(disc("rose", p(f, "rose_diameter"), rt, 0.0));
  g.geoms.push_back(disc("neck", p(f, "neck_diameter"), standoff - rt, rt - 0.002));
  // The bar runs from the spindle to `length` along hand·y, rounded at both ends.
  g.geoms.push_back({"bar", GeomShape::kCapsule, Eigen::Vector3d(r, len / 2 - r, 0),
                     pose({standoff, hand * len / 2, 0}, z_to_y())});
  g.p_FG = Eigen::Vector3d(standoff, hand * len / 2, 0);
  g.axis_F = Eigen::Vector3d(0, hand, 0);
  return g;
}

FixtureGeometry pull_bar(const FixtureSpec& f) {
  FixtureGeometry g;
  const double len = p(f, "length"), standoff = p(f, "standoff"), r = p(f, "diameter") / 2;
  const double post_y = len / 2 - p(f, "post_inset");
  g.geoms.push_back({"bar", GeomShape::kCylinder, Eigen::Vector3d(r, len / 2, 0),
                     pose({standoff, 0, 0}, z_to_y())});
  for (double s : {-1.0, 1.0}) {
    g.geoms.push_back(disc(s < 0 ? "post_left" : "post_right", p(f, "post_diameter"), standoff, 0.0,
                           s * post_y));
  }
  g.p_FG = Eigen::Vector3d(standoff, 0, 0);
  g.axis_F = Eigen::Vector3d::UnitY();
  g.grip_half_length_m = std::max(0.0, post_y - p(f, "post_diameter") / 2);
  return g;
}

FixtureGeometry deadbolt_thumbturn(const FixtureSpec& f) {
  FixtureGeometry g;
  const double rt = p(f, "rose_thickness");
  g.geoms.push_back(disc("rose", p(f, "rose_diameter"), rt, 0.0));
  g.geoms.push_back(box("turn", p(f, "turn_depth"), p(f, "turn_width"), p(f, "turn_length"), rt - 0.001));
  return g;
}

FixtureGeometry key_cylinder(const FixtureSpec& f) {
  FixtureGeometry g;
  const double et = p(f, "escutcheon_thickness");
  g.geoms.push_back(disc("escutcheon", p(f, "escutcheon_diameter"), et, 0.0));
  g.geoms.push_back(disc("cylinder", p(f, "cylinder_diameter"), p(f, "cylinder_length"), et - 0.001));
  return g;
}

FixtureGeometry light_switch(const FixtureSpec& f) {
  FixtureGeometry g;
  const double d = p(f, "depth");
  g.geoms.push_back(box("plate", d, p(f, "width"), p(f, "panel_height"), 0.0));
  g.geoms.push_back(box("rocker", 0.006, 0.6 * p(f, "width"), 0.45 * p(f, "panel_height"), d - 0.001));
  return g;
}

FixtureGeometry card_reader(const FixtureSpec& f) {
  FixtureGeometry g;
  const double d = p(f, "depth"), h = p(f, "panel_height");
  g.geoms.push_back(box("body", d, p(f, "width"), h, 0.0));
  g.geoms.push_back(box("led", 0.003, 0.01, 0.01, d - 0.001, 0.0, 0.35 * h));
  return g;
}

FixtureGeometry flat_panel(const FixtureSpec& f, const char* part) {
  FixtureGeometry g;
  g.geoms.push_back(box(part, p(f, "depth"), p(f, "width"), p(f, "panel_height"), 0.0));
  return g;
}

FixtureGeometry kick_plate(const FixtureSpec& f, double door_width_m) {
  FixtureGeometry g;
  double width = p(f, "width");
  if (width <= 0.0) width = door_width_m - 0.04;
  g.geoms.push_back(box("plate", p(f, "depth"), width, p(f, "panel_height"), 0.0));
  return g;
}

FixtureGeometry hinge(const FixtureSpec& f) {
  // A butt hinge seen from its knuckle side: the leaf on the door face and the knuckle barrel.
  FixtureGeometry g;
  const double r = p(f, "knuckle_diameter") / 2, len = p(f, "length");
  g.geoms.push_back(box("leaf", 0.003, p(f, "leaf_width"), len, 0.0));
  g.geoms.push_back({"knuckle", GeomShape::kCylinder, Eigen::Vector3d(r, len / 2, 0), pose({r, 0, 0})});
  return g;
}

FixtureGeometry door_stop(const FixtureSpec& f) {
  FixtureGeometry g;
  const double len = p(f, "length"), d = p(f, "diameter");
  g.geoms.push_back(disc("base", 1.6 * d, 0.006, 0.0));
  g.geoms.push_back(disc("rod", d, len, 0.005));
  g.geoms.push_back({"tip", GeomShape::kCylinder, Eigen::Vector3d(0.65 * d, 0.01, 0),
                     pose({len + 0.01, 0, 0}, z_to_x())});
  return g;
}

FixtureGeometry coat_hook(const FixtureSpec& f) {
  FixtureGeometry g;
  const double reach = p(f, "reach"), r = p(f, "diameter") / 2;
  g.geoms.push_back(disc("base", 0.035, 0.006, 0.0));
  // The arm rises at 30 degrees away from the surface; a ball ends it.
  const double a = M_PI / 6;
  const Eigen::Vector3d dir(std::cos(a), 0, std::sin(a));
  const double arm = reach / std::cos(a);
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
  g.geoms.push_back({"arm", GeomShape::kCapsule, Eigen::Vector3d(r, arm / 2, 0),
                     pose(Eigen::Vector3d(0.004, 0, 0) + dir * (arm / 2), R)});
  g.geoms.push_back({"ball", GeomShape::kSphere, Eigen::Vector3d(1.6 * r, 0, 0),
                     pose(Eigen::Vector3d(0.004, 0, 0) + dir * arm)});
  return g;
}

std::vector<FixtureKind> make_kinds() {
  const std::vector<Mount> door{Mount::kDoor};
  const std::vector<Mount> door_or_wall{Mount::kDoor, Mount::kWall};
  const std::vector<Mount> wall_or_door{Mount::kWall, Mount::kDoor};
  std::vector<FixtureKind> k;
  k.push_back({"knob", SemanticClass::kKnob, door, 0.95, 0.065, Material::kBrushed,
               {{"rose_diameter", 0.055, 0.03, 0.09}, {"rose_thickness", 0.008, 0.003, 0.02},
                {"neck_diameter", 0.02, 0.01, 0.035}, {"neck_length", 0.025, 0.01, 0.05},
                {"knob_diameter", 0.056, 0.035, 0.08}, {"knob_length", 0.04, 0.02, 0.06}},
               0.85, 1.10});
  k.push_back({"lever", SemanticClass::kLever, door, 1.0, 0.065, Material::kBrushed,
               {{"rose_diameter", 0.05, 0.03, 0.09}, {"rose_thickness", 0.008, 0.003, 0.02},
                {"neck_diameter", 0.018, 0.01, 0.03}, {"standoff", 0.06, 0.04, 0.08},
                {"length", 0.13, 0.08, 0.20}, {"diameter", 0.018, 0.01, 0.03}},
               0.85, 1.10});
  k.push_back({"pull_bar", SemanticClass::kPullBar, door, 1.0, 0.22, Material::kBrushed,
               {{"length", 0.30, 0.15, 0.60}, {"diameter", 0.025, 0.015, 0.04},
                {"standoff", 0.06, 0.04, 0.08}, {"post_diameter", 0.02, 0.01, 0.03},
                {"post_inset", 0.03, 0.0, 0.1}},
               0.85, 1.10});
  k.push_back({"deadbolt_thumbturn", SemanticClass::kDeadboltThumbturn, door, 1.18, 0.065,
               Material::kBrushed,
               {{"rose_diameter", 0.056, 0.03, 0.08}, {"rose_thickness", 0.01, 0.003, 0.02},
                {"turn_length", 0.035, 0.02, 0.05}, {"turn_width", 0.009, 0.005, 0.02},
                {"turn_depth", 0.016, 0.008, 0.03}}});
  k.push_back({"key_cylinder", SemanticClass::kKeyCylinder, door, 1.18, 0.065, Material::kBrushed,
               {{"escutcheon_diameter", 0.045, 0.025, 0.07}, {"escutcheon_thickness", 0.006, 0.002, 0.015},
                {"cylinder_diameter", 0.026, 0.015, 0.04}, {"cylinder_length", 0.012, 0.004, 0.03}}});
  k.push_back({"light_switch", SemanticClass::kLightSwitch, wall_or_door, 1.05, 0.12, Material::kPainted,
               {{"width", 0.08, 0.05, 0.15}, {"panel_height", 0.12, 0.05, 0.2}, {"depth", 0.008, 0.003, 0.02}}});
  k.push_back({"card_reader", SemanticClass::kCardReader, wall_or_door, 1.05, 0.12, Material::kMatte,
               {{"width", 0.055, 0.03, 0.12}, {"panel_height", 0.09, 0.05, 0.16}, {"depth", 0.025, 0.01, 0.05}}});
  k.push_back({"sign", SemanticClass::kSign, door_or_wall, 1.5, kNaN, Material::kPainted,
               {{"width", 0.2, 0.05, 0.6}, {"panel_height", 0.1, 0.03, 0.6}, {"depth", 0.004, 0.001, 0.02}}});
  k.push_back({"push_plate", SemanticClass::kPushPlate, door, 1.1, 0.1, Material::kBrushed,
               {{"width", 0.1, 0.05, 0.3}, {"panel_height", 0.3, 0.1, 0.6}, {"depth", 0.003, 0.001, 0.01}}});
  k.push_back({"kick_plate", SemanticClass::kKickPlate, door, 0.14, kNaN, Material::kBrushed,
               {{"width", 0.0, 0.0, 1.0}, {"panel_height", 0.25, 0.1, 0.4}, {"depth", 0.002, 0.001, 0.01}}});
  k.push_back({"hinge", SemanticClass::kHinge, door, 0.25, kNaN, Material::kBrushed,
               {{"length", 0.1, 0.05, 0.15}, {"knuckle_diameter", 0.014, 0.008, 0.025},
                {"leaf_width", 0.03, 0.015, 0.05}}});
  k.push_back({"door_stop", SemanticClass::kDoorStop, wall_or_door, 0.12, 0.2, Material::kBrushed,
               {{"length", 0.07, 0.03, 0.12}, {"diameter", 0.016, 0.008, 0.03}}});
  k.push_back({"coat_hook", SemanticClass::kCoatHook, door_or_wall, 1.7, kNaN, Material::kBrushed,
               {{"reach", 0.05, 0.02, 0.1}, {"diameter", 0.01, 0.005, 0.02}}});
  return k;
}

}  // namespace

const std::vector<FixtureKind>& fixture_kinds() {
  static const std::vector<FixtureKind> kinds = make_kinds();
  return kinds;
}

const FixtureKind* find_fixture_kind(const std::string& name) {
  for (const auto& k : fixture_kinds()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

FixtureGeometry build_fixture_geometry(const FixtureSpec& f, double door_width_m) {
  const std::string& k = f.kind;
  if (k == "knob") return knob(f);
  if (k == "lever") return lever(f);
  if (k == "pull_bar") return pull_bar(f);
  if (k == "deadbolt_thumbturn") return deadbolt_thumbturn(f);
  if (k == "key_cylinder") return key_cylinder(f);
  if (k == "light_switch") return light_switch(f);
  if (k == "card_reader") return card_reader(f);
  if (k == "sign") return flat_panel(f, "panel");
  if (k == "push_plate") return flat_panel(f, "plate");
  if (k == "kick_plate") return kick_plate(f, door_width_m);
  if (k == "hinge") return hinge(f);
  if (k == "door_stop") return door_stop(f);
  if (k == "coat_hook") return coat_hook(f);
  return {};
}

Eigen::Vector4d default_rgba(Material material) {
  switch (material) {
    case Material::kMatte: return {0.12, 0.12, 0.12, 1.0};
    case Material::kPainted: return {0.92, 0.92, 0.90, 1.0};
    case Material::kBrushed: return {0.62, 0.62, 0.60, 1.0};
    case Material::kChrome: return {0.85, 0.86, 0.88, 1.0};
  }
  return {0.5, 0.5, 0.5, 1.0};
}

}  // namespace doorsim::scenes
