#pragma once
// The fixture library: handles (thesis Types 1 and 2), look-alike distractors and clutter
// (furniture, objects; Type 0). Each kind has a semantic class, allowed mounts, default placement
// and material, and a set of named size parameters (m) with defaults and ranges. Its geometry is
// built in the fixture frame F: for door and wall mounts, origin at the mount point on the
// surface, x out of the surface towards the robot, y along the surface (W's y when the door is
// closed), z up; for floor mounts, origin on the floor below the middle of the object's back,
// x out of the wall, y along it, z up.
//
// The kinds are defined by family of shape in scenes/src/fixtures/ (handles.cpp,
// look_alikes.cpp, clutter.cpp); each kind carries its own geometry builder.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/scenes/scene_spec.h"

namespace doorsim::scenes {

enum class GeomShape { kBox, kSphere, kCapsule, kEllipsoid, kCylinder };

/// A primitive in MuJoCo's size conventions: box half-sizes; sphere radius; capsule and cylinder
/// radius and half-length along local z; ellipsoid radii.
struct LocalGeom {
  std::string part;  ///< "rose", "neck", "bar", …
  GeomShape shape = GeomShape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();
  /// The part's own class when it is not the fixture's (a lever's backplate and keyhole, a
  /// cabinet's handles, a desk's monitor); nullopt: the kind's class.
  std::optional<SemanticClass> cls = std::nullopt;
  /// The part's own colour when the fixture's colour does not apply to it (a monitor's black
  /// screen on a wooden desk, a plant's leaves); nullopt: the fixture's colour.
  std::optional<Eigen::Vector4d> rgba = std::nullopt;
};

struct FixtureGeometry {
  std::vector<LocalGeom> geoms;
  /// Handles only: where a gripper closes (p_FG) and the grip's axis (bar direction for levers
  /// and bars, the spindle direction for knobs).
  std::optional<Eigen::Vector3d> p_FG;
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitX();
  /// Half the length of the graspable span along axis_F around p_FG (pull bars: between the
  /// posts); 0 for a grasp point (knobs, levers).
  double grip_half_length_m = 0.0;
};

struct ParamDef {
  std::string name;
  double fallback = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

/// Builds a kind's primitives in F from its spec (params filled in); `door_width_m` sizes
/// door-wide fixtures (kick plates).
using FixtureBuilder = FixtureGeometry (*)(const FixtureSpec& fixture, double door_width_m);

struct FixtureKind {
  std::string name;
  SemanticClass cls = SemanticClass::kNone;
  std::vector<Mount> mounts;  ///< first is the default
  double default_height_m = 1.0;
  double default_backset_m = 0.065;  ///< NaN: centred on the door
  Material default_material = Material::kMatte;
  std::vector<ParamDef> params;
  /// Allowed centre heights (handles: 0.85–1.10 m).
  double min_height_m = 0.02;
  double max_height_m = 2.5;
  FixtureBuilder build = nullptr;
  /// Colour when the spec gives none (a fire alarm is red); nullopt: the material's default.
  std::optional<Eigen::Vector3d> default_color = std::nullopt;
};

const std::vector<FixtureKind>& fixture_kinds();
const FixtureKind* find_fixture_kind(const std::string& name);
/// True when `kind` names a door-handle kind (its class is a handle class: knob, lever, pull
/// bar, whatever its shape); false for look-alikes, clutter and unknown names.
bool is_handle_kind(const std::string& kind);

/// Builds the fixture's primitives in F. `door_width_m` sizes door-wide fixtures (kick plates).
FixtureGeometry build_fixture_geometry(const FixtureSpec& fixture, double door_width_m);

/// Default colour for a material when the spec gives none.
Eigen::Vector4d default_rgba(Material material);

}  // namespace doorsim::scenes
