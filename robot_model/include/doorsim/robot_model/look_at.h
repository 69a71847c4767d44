#pragma once
// Aim REEM's head: choose pan (head_1) and tilt (head_2), within their limits, so that the
// camera's optical axis (+z of C) passes through a world point.
#include <Eigen/Geometry>

#include "doorsim/robot_model/reem_model.h"

namespace doorsim::robot_model {

struct LookAtResult {
  JointValues joints;        ///< `torso` joints as given, head_1/head_2 solved and clamped
  double error_rad = 0.0;    ///< angle between the optical axis and the ray to the target
  bool reachable = false;    ///< error below 1 mrad with the head inside its limits
};

/// Solves pan/tilt by Gauss–Newton on the target's normalized image coordinates (the camera is
/// offset from both head axes, so there is no closed form). Torso joints are kept from `torso`.
/// When the target is outside the head's range, the closest reachable aim is returned with
/// reachable = false.
LookAtResult look_at(const ReemModel& model, const Eigen::Isometry3d& X_WB,
                     const Eigen::Vector3d& p_WT, const JointValues& torso = {});

}  // namespace doorsim::robot_model
