#include "doorsim/robot_model/base_pose.h"

#include <cmath>

namespace doorsim::robot_model {

Eigen::Isometry3d base_pose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  X_WB.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WB;
}

Eigen::Isometry3d base_pose(const Approach& a) {
  return base_pose(a.distance_m, -a.lateral_m, M_PI + a.yaw_rad);
}

}  // namespace doorsim::robot_model
