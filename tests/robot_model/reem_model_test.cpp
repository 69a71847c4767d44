#include "doorsim/robot_model/reem_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/robot_model/base_pose.h"

namespace doorsim::robot_model {
namespace {

TEST(ReemModel, AllZeroCheckValuesFromDesign) {
  const ReemModel model = ReemModel::load_default();
  const Eigen::Isometry3d X_BC = model.X_BC({});
  EXPECT_NEAR(X_BC.translation().x(), -0.035, 1.5e-3);
  EXPECT_NEAR(X_BC.translation().y(), 0.000, 1.5e-3);
  EXPECT_NEAR(X_BC.translation().z(), 1.733, 1.5e-3);
  const Eigen::Vector3d z_B = X_BC.linear().col(2);
  EXPECT_NEAR(z_B.x(), 0.897, 2e-3);
  EXPECT_NEAR(z_B.y(), 0.001, 2e-3);
  EXPECT_NEAR(z_B.z(), -0.442, 2e-3);
  // About 26 degrees below the horizon.
  EXPECT_NEAR(std::asin(-z_B.z()) * 180.0 / M_PI, 26.2, 0.5);
}

TEST(ReemModel, TiltedCheckValueFromDesign) {
  const ReemModel model = ReemModel::load_default();
  JointValues q;
  q.head_2 = 0.3;
  const Eigen::Vector3d z_B = model.X_BC(q).linear().col(2);
  EXPECT_NEAR(z_B.x(), 0.726, 2e-3);
  EXPECT_NEAR(z_B.y(), 0.001, 2e-3);
  EXPECT_NEAR(z_B.z(), -0.687, 2e-3);
}

TEST(ReemModel, OpticalFrameIsRosOptical) {
  // x right, y down: with all joints zero the camera's x axis points to the robot's right (-y_B)
  // and its y axis has a downward component.
  const ReemModel model = ReemModel::load_default();
  const Eigen::Matrix3d R_BC = model.X_BC({}).linear();
  EXPECT_LT(R_BC.col(0).y(), -0.99);
  EXPECT_LT(R_BC.col(1).z(), -0.8);
}

TEST(ReemModel, PanTurnsTheViewLeft) {
  const ReemModel model = ReemModel::load_default();
  JointValues q;
  q.head_1 = 0.5;
  const Eigen::Vector3d z_B = model.X_BC(q).linear().col(2);
  EXPECT_GT(z_B.y(), 0.3);  // positive pan looks to the robot's left (+y_B)
}

TEST(ReemModel, JointLimitsAreInputErrors) {
  const ReemModel model = ReemModel::load_default();
  EXPECT_NEAR(model.head_1_limit().upper, 75.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(model.head_2_limit().lower, -15.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(model.torso_2_limit().upper, 45.0 * M_PI / 180.0, 1e-6);
  JointValues q;
  q.head_2 = 0.80;  // beyond 45 deg
  EXPECT_THROW(model.X_BC(q), InputError);
  q = {};
  q.head_1 = -1.32;
  try {
    model.X_BC(q);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("head_1_joint"), std::string::npos) << e.what();
  }
  q = {};
  q.torso_1 = std::nan("");
  EXPECT_THROW(model.X_BC(q), InputError);
  q = {};
  q.head_2 = 0.785;  // inside
  EXPECT_NO_THROW(model.X_BC(q));
}

TEST(ReemModel, MissingOrBrokenUrdfIsInputError) {
  EXPECT_THROW(ReemModel::load("/nonexistent/reem.urdf"), InputError);
  const auto path = std::filesystem::temp_directory_path() / "doorsim_broken.urdf";
  std::ofstream(path) << "<robot name='x'><link name='base_footprint'/></robot>";
  EXPECT_THROW(ReemModel::load(path), InputError);
  std::ofstream(path) << "not xml at all <<<";
  EXPECT_THROW(ReemModel::load(path), InputError);
  std::filesystem::remove(path);
}

TEST(BasePose, ApproachFacesTheDoor) {
  // 1 m in front of the door, centred, facing it: base at (1, 0) with yaw 180 deg.
  const Eigen::Isometry3d X_WB = base_pose(Approach{1.0, 0.0, 0.0});
  EXPECT_NEAR(X_WB.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(X_WB.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(X_WB.linear().col(0).x(), -1.0, 1e-12);
  // Lateral + is the robot's left when facing the door, which is -y in W.
  const Eigen::Isometry3d X_WB2 = base_pose(Approach{1.0, 0.3, 0.0});
  EXPECT_NEAR(X_WB2.translation().y(), -0.3, 1e-12);
  const Eigen::Vector3d left_W = X_WB2.linear().col(1);
  EXPECT_NEAR(left_W.y(), -1.0, 1e-12);
}

}  // namespace
}  // namespace doorsim::robot_model
