#pragma once
// Parsing of the command line's compound values ("x y yaw_deg" and the like) into typed values,
// with InputErrors that name the option and the value.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/robot_model/base_pose.h"
#include "doorsim/robot_model/reem_model.h"

namespace doorsim::tools {

/// `count` whitespace- or comma-separated finite numbers.
std::vector<double> parse_numbers(const std::string& option, const std::string& text, std::size_t count);

/// --approach "distance_m lateral_m yaw_deg"
robot_model::Approach parse_approach(const std::string& option, const std::string& text);
/// --base "x_m y_m yaw_deg" → X_WB
Eigen::Isometry3d parse_base(const std::string& option, const std::string& text);
/// --head "pan_deg tilt_deg"
void parse_head(const std::string& option, const std::string& text, robot_model::JointValues& q);

/// --camera-pose "x y z roll pitch yaw" (m, deg) → X_BC: R = Rz(yaw) Ry(pitch) Rx(roll) of the
/// camera's body axes (x forward, y left, z up), turned into the optical frame (z forward, x right).
Eigen::Isometry3d parse_camera_pose(const std::string& text);
/// The camera pose a real frame was taken with, from --joints "t1 t2 h1 h2" (deg, through REEM's
/// URDF) or --camera-pose; nothing when neither is given (--auto-level then finds it per frame).
std::optional<Eigen::Isometry3d> given_camera_pose(const std::string& joints, const std::string& camera_pose);

}  // namespace doorsim::tools
