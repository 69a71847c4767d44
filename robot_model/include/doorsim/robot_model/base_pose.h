#pragma once
// The robot base pose on the floor, X_WB, from a world pose or from an approach to the door.
//
// W (DESIGN.md): origin on the floor below the centre of the door opening, in the wall's
// robot-side surface; +x out of the wall into the robot's room, +z up. A robot facing the door
// looks along -x, so its left is -y.
#include <Eigen/Geometry>

namespace doorsim::robot_model {

/// Base on the floor at (x_m, y_m) with heading yaw_rad about +z (yaw 0 looks along +x).
Eigen::Isometry3d base_pose(double x_m, double y_m, double yaw_rad);

/// An approach, written relative to the door: distance from the wall, lateral offset along the
/// wall (+ to the robot's left when it faces the door), and yaw relative to facing the door
/// (+ turns the robot to its left).
struct Approach {
  double distance_m = 1.0;
  double lateral_m = 0.0;
  double yaw_rad = 0.0;
};

/// X_WB for an approach: base at (distance, -lateral) with heading 180° + yaw.
Eigen::Isometry3d base_pose(const Approach& approach);

}  // namespace doorsim::robot_model
