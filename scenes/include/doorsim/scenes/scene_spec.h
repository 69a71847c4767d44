#pragma once
// A door scene specification, as read from YAML (see scenes/README.md for the schema).
//
// All positions are in the world frame W (DESIGN.md): origin on the floor below the centre of the
// door opening, in the wall's robot-side surface, +x out of the wall into the robot's room, +z up.
// "Left" and "right" are as seen by the robot facing the door, so left is -y in W.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "doorsim/scenes/semantic_class.h"

namespace doorsim::scenes {

enum class HingeSide { kLeft, kRight };
/// Where a fixture is: on the door leaf, on the wall's robot-side surface, or standing on the
/// floor in front of the wall (furniture, objects).
enum class Mount { kDoor, kWall, kFloor };

struct WallSpec {
  double width_m = 4.0;
  double height_m = 2.6;
  double thickness_m = 0.12;
  Eigen::Vector4d rgba{0.86, 0.85, 0.80, 1.0};
  Material material = Material::kMatte;
};

struct FloorSpec {
  double depth_m = 6.0;  ///< how far the floor reaches into the robot's room
  Eigen::Vector4d rgba{0.45, 0.42, 0.38, 1.0};
  Material material = Material::kMatte;
};

struct DoorSpec {
  bool present = true;        ///< false: a plain wall with no opening
  double width_m = 0.9;       ///< leaf width, 0.7–1.0 m
  double height_m = 2.03;     ///< leaf height, 1.9–2.2 m
  double thickness_m = 0.04;
  double recess_m = 0.02;     ///< robot-side face of the closed leaf lies at x = -recess
  double ajar_rad = 0.0;      ///< opening angle, away from the robot
  HingeSide hinge_side = HingeSide::kLeft;
  Eigen::Vector4d rgba{0.55, 0.38, 0.22, 1.0};
  Material material = Material::kPainted;
};

/// The casing (architrave) around the opening, on the wall's surface. width 0: none.
struct FrameSpec {
  double width_m = 0.07;
  double depth_m = 0.015;  ///< how far it stands out of the wall
  Eigen::Vector4d rgba{0.95, 0.95, 0.93, 1.0};
  Material material = Material::kPainted;
};

struct FixtureSpec {
  std::string kind;             ///< a name from fixture_kinds()
  Mount mount = Mount::kDoor;
  double height_m = 0.0;        ///< door and wall mounts: centre height above the floor (floor: 0)
  double backset_m = 0.0;       ///< door mount: centre's distance from the latch edge
  double y_m = 0.0;             ///< wall and floor mounts: centre's lateral position in W
  double x_m = 0.0;             ///< floor mount: gap between the wall surface and the object's back
  int hand = 0;                 ///< levers: -1 bar points to the robot's left, +1 right, 0 auto
  Material material = Material::kMatte;
  Eigen::Vector4d rgba{0.1, 0.1, 0.1, 1.0};
  std::map<std::string, double> params;  ///< kind-specific sizes, defaults filled in
};

struct SceneSpec {
  std::string name;
  std::string family;  ///< the door design; train/validation/test splits are drawn by family
  std::string description;
  std::string source_file;  ///< where it was read from, for error messages
  WallSpec wall;
  FloorSpec floor;
  DoorSpec door;
  FrameSpec frame;
  std::vector<FixtureSpec> fixtures;
};

/// Reads and validates a spec file; any problem is an InputError naming the file and key.
SceneSpec load_scene_spec(const std::filesystem::path& file);
/// The same from YAML text; `file_label` names it in errors.
SceneSpec parse_scene_spec(const std::string& yaml_text, const std::string& file_label);

std::string to_string(HingeSide side);
std::string to_string(Mount mount);

}  // namespace doorsim::scenes
