#pragma once
// Parsing of the command line's compound values ("x y yaw_deg" and the like) into typed values,
// with InputErrors that name the option and the value.
#include <Eigen/Geometry>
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

}  // namespace doorsim::tools
