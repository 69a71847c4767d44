#include "cli_values.h"

#include <cmath>
#include <sstream>

#include "doorsim/core/input_error.h"

namespace doorsim::tools {

std::vector<double> parse_numbers(const std::string& option, const std::string& text, std::size_t count) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(v)) {
      throw InputError("command line", option, "'" + text + "'", "'" + token + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    throw InputError("command line", option, "'" + text + "'",
                     "expected " + std::to_string(count) + " numbers, got " + std::to_string(values.size()));
  }
  return values;
}

robot_model::Approach parse_approach(const std::string& option, const std::string& text) {
  const auto v = parse_numbers(option, text, 3);
  if (v[0] < 0.3 || v[0] > 6.0) {
    throw InputError("command line", option, "'" + text + "'", "distance must be within [0.3, 6] m");
  }
  if (std::abs(v[1]) > 3.0) throw InputError("command line", option, "'" + text + "'", "lateral offset must be within ±3 m");
  if (std::abs(v[2]) > 180.0) throw InputError("command line", option, "'" + text + "'", "yaw must be within ±180 deg");
  return {v[0], v[1], v[2] * M_PI / 180.0};
}

Eigen::Isometry3d parse_base(const std::string& option, const std::string& text) {
  const auto v = parse_numbers(option, text, 3);
  if (v[0] < 0.3 || v[0] > 10.0 || std::abs(v[1]) > 10.0) {
    throw InputError("command line", option, "'" + text + "'",
                     "base must stand in the robot's room: x within [0.3, 10] m, |y| <= 10 m");
  }
  return robot_model::base_pose(v[0], v[1], v[2] * M_PI / 180.0);
}

void parse_head(const std::string& option, const std::string& text, robot_model::JointValues& q) {
  const auto v = parse_numbers(option, text, 2);
  q.head_1 = v[0] * M_PI / 180.0;
  q.head_2 = v[1] * M_PI / 180.0;
}

Eigen::Isometry3d parse_camera_pose(const std::string& text) {
  const auto v = parse_numbers("--camera-pose", text, 6);
  const double d = M_PI / 180.0;
  Eigen::Matrix3d R_body = (Eigen::AngleAxisd(v[5] * d, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(v[4] * d, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(v[3] * d, Eigen::Vector3d::UnitX()))
                               .toRotationMatrix();
  Eigen::Matrix3d body_to_optical;  // columns: optical x, y, z in body axes
  body_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_body * body_to_optical;
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

std::optional<Eigen::Isometry3d> given_camera_pose(const std::string& joints, const std::string& camera_pose) {
  if (!joints.empty()) {
    const auto q = parse_numbers("--joints", joints, 4);
    robot_model::JointValues jv{q[0] * M_PI / 180, q[1] * M_PI / 180, q[2] * M_PI / 180, q[3] * M_PI / 180};
    return robot_model::ReemModel::load_default().X_BC(jv);
  }
  if (!camera_pose.empty()) return parse_camera_pose(camera_pose);
  return std::nullopt;
}

}  // namespace doorsim::tools
