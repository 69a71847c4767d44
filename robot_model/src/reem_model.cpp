#include "doorsim/robot_model/reem_model.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"

namespace doorsim::robot_model {
namespace {

constexpr const char* kBaseLink = "base_footprint";
constexpr const char* kCameraLink = "head_mount_xtion_optical_frame";

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

int value_index_of(const std::string& joint_name) {
  const auto& names = joint_names();
  for (int i = 0; i < 4; ++i) {
    if (joint_name == names[i]) return i;
  }
  return -1;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

const std::array<const char*, 4>& joint_names() {
  static const std::array<const char*, 4> names = {"torso_1_joint", "torso_2_joint",
                                                   "head_1_joint", "head_2_joint"};
  return names;
}

double joint_value(const JointValues& q, int index) {
  switch (index) {
    case 0: return q.torso_1;
    case 1: return q.torso_2;
    case 2: return q.head_1;
    default: return q.head_2;
  }
}

ReemModel ReemModel::load(const std::filesystem::path& urdf_file) {
  std::ifstream in(urdf_file);
  if (!in) throw InputError(urdf_file.string(), "", "", "cannot open URDF file");
  std::stringstream text;
  text << in.rdbuf();
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(text.str());
  if (!urdf_model) throw InputError(urdf_file.string(), "", "", "not a valid URDF document");

  ReemModel model;
  model.file_ = urdf_file.string();
  // Walk from the camera link up to the base, then reverse.
  std::vector<ChainJoint> reversed;
  urdf::LinkConstSharedPtr link = urdf_model->getLink(kCameraLink);
  if (!link) throw InputError(model.file_, "link", kCameraLink, "link missing from URDF");
  std::array<bool, 4> seen{};
  while (link && link->name != kBaseLink) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) throw InputError(model.file_, "link", link->name, "not connected to base_footprint");
    ChainJoint cj;
    cj.name = joint->name;
    cj.X_parent_joint = to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::REVOLUTE) {
      cj.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
      cj.value_index = value_index_of(joint->name);
      if (cj.value_index < 0) {
        throw InputError(model.file_, "joint", joint->name, "unexpected revolute joint in head chain");
      }
      if (!joint->limits) throw InputError(model.file_, "joint", joint->name, "revolute joint without limits");
      model.limits_[cj.value_index] = {joint->limits->lower, joint->limits->upper};
      seen[cj.value_index] = true;
    } else if (joint->type != urdf::Joint::FIXED) {
      throw InputError(model.file_, "joint", joint->name, "only fixed and revolute joints are supported");
    }
    reversed.push_back(cj);
    link = urdf_model->getLink(joint->parent_link_name);
  }
  if (!link) throw InputError(model.file_, "link", kBaseLink, "link missing from URDF");
  for (int i = 0; i < 4; ++i) {
    if (!seen[i]) throw InputError(model.file_, "joint", joint_names()[i], "joint missing from head chain");
  }
  model.chain_.assign(reversed.rbegin(), reversed.rend());
  return model;
}

ReemModel ReemModel::load_default() { return load(data_dir() / "robot_model" / "reem.urdf"); }

void ReemModel::check_limits(const JointValues& q) const {
  for (int i = 0; i < 4; ++i) {
    const double v = joint_value(q, i);
    const JointLimit lim = limits_[i];
    if (!std::isfinite(v) || v < lim.lower - 1e-9 || v > lim.upper + 1e-9) {
      throw InputError(file_, joint_names()[i], fmt(v) + " rad",
                       "joint value outside its limits [" + fmt(lim.lower) + ", " + fmt(lim.upper) +
                           "] rad");
    }
  }
}

Eigen::Isometry3d ReemModel::X_BC(const JointValues& q) const {
  check_limits(q);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const ChainJoint& j : chain_) {
    X = X * j.X_parent_joint;
    if (j.value_index >= 0) {
      X = X * Eigen::AngleAxisd(joint_value(q, j.value_index), j.axis);
    }
  }
  return X;
}

Eigen::Isometry3d ReemModel::X_WC(const Eigen::Isometry3d& X_WB, const JointValues& q) const {
  return X_WB * X_BC(q);
}

}  // namespace doorsim::robot_model
