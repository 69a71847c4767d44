#pragma once
// Scene truth: what a perfect detector would report, and what every geom in the scene is.
// All poses and points are in the world frame W (DESIGN.md).
#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <vector>

#include "doorsim/scenes/scene_spec.h"
#include "doorsim/scenes/semantic_class.h"

namespace doorsim::scenes {

/// Which side of the door's vertical centre line a handle is on, as seen from the robot's side.
enum class Side { kLeft, kRight };
std::string to_string(Side side);

struct HandleTruth {
  int fixture_index = -1;
  std::string name;        ///< fixture name, e.g. "f0_lever"
  std::string kind;        ///< knob, lever, pull_bar
  int type = 0;            ///< thesis type: 1 round knob, 2 lever or bar
  Side side = Side::kLeft;
  Material material = Material::kMatte;
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();    ///< grasp point
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX(); ///< bar direction (levers, bars); spindle (knobs)
  /// The graspable span is p_WG ± grip_half_length_m · axis_W (pull bars, between their posts);
  /// 0: a grasp point. A detection is on the handle when it is within 5 cm of that span.
  double grip_half_length_m = 0.0;
  /// Distance from a point to the graspable span, m.
  double distance_m(const Eigen::Vector3d& p_W) const {
    const double t = std::clamp((p_W - p_WG).dot(axis_W.normalized()), -grip_half_length_m, grip_half_length_m);
    return (p_W - (p_WG + t * axis_W.normalized())).norm();
  }
};

struct FixtureTruth {
  std::string name;
  std::string kind;
  SemanticClass cls = SemanticClass::kNone;
  Material material = Material::kMatte;
  Mount mount = Mount::kDoor;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< fixture frame (mount point)
};

/// One rendered primitive. Its index in SceneTruth::geoms is its order in the MJCF.
struct GeomTruth {
  std::string name;
  SemanticClass cls = SemanticClass::kNone;
  Material material = Material::kMatte;
  int fixture_index = -1;  ///< -1 for wall, floor, door leaf, frame
};

struct DoorTruth {
  bool present = false;
  HingeSide hinge_side = HingeSide::kLeft;
  double width_m = 0.0;
  double height_m = 0.0;
  double ajar_rad = 0.0;
  /// Door frame D: origin at the hinge edge, floor level, on the leaf's robot-side face; axes
  /// aligned with W when the door is closed.
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
  /// Unit normal of the leaf's robot-side face (points into the robot's room).
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitX();
};

struct SceneTruth {
  std::string scene;
  std::string family;
  DoorTruth door;
  std::vector<HandleTruth> handles;
  std::vector<FixtureTruth> fixtures;
  std::vector<GeomTruth> geoms;
};

}  // namespace doorsim::scenes
