#include "doorsim/robot_model/look_at.h"

#include <algorithm>
#include <cmath>

namespace doorsim::robot_model {
namespace {

// Target in normalized image coordinates (x/z, y/z) plus a flag for "in front of the camera".
Eigen::Vector2d image_offset(const ReemModel& model, const Eigen::Isometry3d& X_WB,
                             const Eigen::Vector3d& p_WT, const JointValues& q) {
  const Eigen::Vector3d p_CT = model.X_WC(X_WB, q).inverse() * p_WT;
  // Behind or beside the camera: use the angles instead so the solver still moves the right way.
  const double z = std::max(p_CT.z(), 1e-3);
  return Eigen::Vector2d(std::atan2(p_CT.x(), z), std::atan2(p_CT.y(), z));
}

double clamp_to(double v, JointLimit lim) { return std::clamp(v, lim.lower, lim.upper); }

}  // namespace

LookAtResult look_at(const ReemModel& model, const Eigen::Isometry3d& X_WB,
                     const Eigen::Vector3d& p_WT, const JointValues& torso) {
  JointValues q = torso;
  q.head_1 = 0.0;
  q.head_2 = 0.0;
  const JointLimit pan = model.head_1_limit();
  const JointLimit tilt = model.head_2_limit();
  for (int iter = 0; iter < 50; ++iter) {
    const Eigen::Vector2d e = image_offset(model, X_WB, p_WT, q);
    if (e.norm() < 1e-9) break;
    Eigen::Matrix2d J;
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      JointValues qh = q;
      double& v = (k == 0) ? qh.head_1 : qh.head_2;
      const JointLimit lim = (k == 0) ? pan : tilt;
      // One-sided difference that stays inside the limits.
      const double step = (v + h <= lim.upper) ? h : -h;
      v += step;
      J.col(k) = (image_offset(model, X_WB, p_WT, qh) - e) / step;
    }
    const Eigen::Vector2d dq = J.colPivHouseholderQr().solve(-e);
    if (!dq.allFinite()) break;
    q.head_1 = clamp_to(q.head_1 + dq.x(), pan);
    q.head_2 = clamp_to(q.head_2 + dq.y(), tilt);
  }
  LookAtResult result;
  result.joints = q;
  const Eigen::Isometry3d X_WC = model.X_WC(X_WB, q);
  const Eigen::Vector3d ray = (p_WT - X_WC.translation()).normalized();
  const Eigen::Vector3d axis = X_WC.linear().col(2);
  result.error_rad = std::acos(std::clamp(ray.dot(axis), -1.0, 1.0));
  result.reachable = result.error_rad < 1e-3;
  return result;
}

}  // namespace doorsim::robot_model
