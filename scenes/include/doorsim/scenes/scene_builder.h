#pragma once
// Turns a SceneSpec into world-frame primitives and scene truth, then into MJCF text.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/scene_spec.h"
#include "doorsim/scenes/scene_truth.h"

namespace doorsim::scenes {

/// A primitive placed in W (MuJoCo size conventions, see LocalGeom).
struct GeomSpec {
  std::string name;
  GeomShape shape = GeomShape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{1, 1, 1, 1};
  Material material = Material::kMatte;
  SemanticClass cls = SemanticClass::kNone;
  int fixture_index = -1;
};

struct SceneBuild {
  SceneSpec spec;
  std::vector<GeomSpec> geoms;  ///< in MJCF order; geoms[i] ↔ truth.geoms[i]
  SceneTruth truth;
};

/// Places every part of the scene. A fixture that does not fit its surface (off the door leaf,
/// over the opening, off the wall) is an InputError naming the spec file and fixtures[i].
SceneBuild build_scene(const SceneSpec& spec);

struct MjcfOptions {
  int offscreen_width = 640;   ///< <visual><global offwidth offheight/>: the render buffer size
  int offscreen_height = 480;
};

/// MJCF text of the scene: static geoms in the worldbody, one material per finish, a light.
std::string to_mjcf(const SceneBuild& build, const MjcfOptions& options = {});

/// Axis-aligned half-extents in W of a placed primitive.
Eigen::Vector3d aabb_half_extents(const GeomSpec& g);
/// Signed distance-like test: true when p_W lies inside (or within tol of) the primitive.
bool contains_point(const GeomSpec& g, const Eigen::Vector3d& p_W, double tol_m = 1e-6);

}  // namespace doorsim::scenes
