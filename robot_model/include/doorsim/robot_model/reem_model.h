#pragma once
// REEM's head-camera kinematics, loaded from robot_model/reem.urdf with urdfdom.
//
// Frames (DESIGN.md): W world, B robot base_footprint (x forward, z up), C the Xtion's optical
// frame (z forward along the viewing direction, x right, y down). Joint values are in rad.
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace doorsim::robot_model {

/// The four revolute joints of the head chain, in rad.
struct JointValues {
  double torso_1 = 0.0;  ///< torso yaw (about base z)
  double torso_2 = 0.0;  ///< torso pitch
  double head_1 = 0.0;   ///< head pan
  double head_2 = 0.0;   ///< head tilt (positive looks further down)
};

struct JointLimit {
  double lower = 0.0;
  double upper = 0.0;
};

class ReemModel {
 public:
  /// Loads the chain base_footprint → head_mount_xtion_optical_frame from a URDF file.
  /// A missing file, a parse error or a missing link/joint is an InputError.
  static ReemModel load(const std::filesystem::path& urdf_file);
  /// Loads the shipped robot_model/reem.urdf.
  static ReemModel load_default();

  /// Pose of the camera optical frame C in base_footprint B. Joint values outside their limits
  /// (or not finite) are an InputError naming the joint.
  Eigen::Isometry3d X_BC(const JointValues& q) const;
  /// Pose of C in the world, for a base pose X_WB.
  Eigen::Isometry3d X_WC(const Eigen::Isometry3d& X_WB, const JointValues& q) const;

  /// Limits by URDF joint name order: torso_1, torso_2, head_1, head_2.
  JointLimit torso_1_limit() const { return limits_[0]; }
  JointLimit torso_2_limit() const { return limits_[1]; }
  JointLimit head_1_limit() const { return limits_[2]; }
  JointLimit head_2_limit() const { return limits_[3]; }
  /// Throws InputError when any value is outside its limit.
  void check_limits(const JointValues& q) const;

  const std::string& source_file() const { return file_; }

 private:
  struct ChainJoint {
    std::string name;
    Eigen::Isometry3d X_parent_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int value_index = -1;  ///< index into JointValues order, -1 for a fixed joint
  };
  std::vector<ChainJoint> chain_;     ///< from base_footprint towards the optical frame
  std::array<JointLimit, 4> limits_;  ///< torso_1, torso_2, head_1, head_2
  std::string file_;
};

/// Names of the revolute joints in JointValues order.
const std::array<const char*, 4>& joint_names();
/// Joint value by JointValues order (0 torso_1 … 3 head_2).
double joint_value(const JointValues& q, int index);

}  // namespace doorsim::robot_model
