#include "doorsim/robot_model/look_at.h"

#include <gtest/gtest.h>

#include "doorsim/robot_model/base_pose.h"

namespace doorsim::robot_model {
namespace {

TEST(LookAt, HitsReachableTargetsWithinLimits) {
  const ReemModel model = ReemModel::load_default();
  const Eigen::Isometry3d X_WB = base_pose(Approach{1.0, 0.0, 0.0});
  for (const Eigen::Vector3d& p_WT : {Eigen::Vector3d(0.06, 0.4, 0.95), Eigen::Vector3d(0.0, -0.35, 1.0),
                                     Eigen::Vector3d(0.0, 0.0, 1.5), Eigen::Vector3d(-0.5, 0.8, 0.9)}) {
    const LookAtResult r = look_at(model, X_WB, p_WT);
    EXPECT_TRUE(r.reachable) << p_WT.transpose();
    EXPECT_LT(r.error_rad, 1e-4);
    EXPECT_NO_THROW(model.check_limits(r.joints));
    // The target lies on the optical axis, in front of the camera.
    const Eigen::Vector3d p_CT = model.X_WC(X_WB, r.joints).inverse() * p_WT;
    EXPECT_GT(p_CT.z(), 0.0);
    EXPECT_NEAR(p_CT.x() / p_CT.z(), 0.0, 1e-4);
    EXPECT_NEAR(p_CT.y() / p_CT.z(), 0.0, 1e-4);
  }
}

TEST(LookAt, UnreachableTargetIsClampedAndFlagged) {
  const ReemModel model = ReemModel::load_default();
  const Eigen::Isometry3d X_WB = base_pose(Approach{1.0, 0.0, 0.0});
  // Right below the robot's feet: the head cannot tilt that far.
  const LookAtResult r = look_at(model, X_WB, Eigen::Vector3d(1.05, 0.0, 0.0));
  EXPECT_FALSE(r.reachable);
  EXPECT_NO_THROW(model.check_limits(r.joints));
  EXPECT_NEAR(r.joints.head_2, model.head_2_limit().upper, 1e-9);
}

TEST(LookAt, KeepsTorsoJoints) {
  const ReemModel model = ReemModel::load_default();
  JointValues torso;
  torso.torso_1 = 0.2;
  const LookAtResult r = look_at(model, base_pose(Approach{1.2, 0.1, 0.2}), {0.0, 0.3, 0.9}, torso);
  EXPECT_DOUBLE_EQ(r.joints.torso_1, 0.2);
  EXPECT_TRUE(r.reachable);
}

}  // namespace
}  // namespace doorsim::robot_model
