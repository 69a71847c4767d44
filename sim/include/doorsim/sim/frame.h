#pragma once
// A Frame: everything one view of a scene produces, in the conventions a real robot's driver
// uses (OpenNI/ROS), so that perception code cannot tell it from a recorded frame.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <opencv2/core.hpp>

#include "doorsim/robot_model/camera_intrinsics.h"
#include "doorsim/robot_model/reem_model.h"
#include "doorsim/scenes/scene_truth.h"

#include "doorsim/core/pcl_fwd.h"  // keeps PCL's heavy headers out of everything that includes a Frame

namespace doorsim::sim {

struct Frame {
  robot_model::CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< robot base on the floor
  robot_model::JointValues joints;                         ///< head chain joint values, rad
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera optical frame in W
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();  ///< the same in the robot base

  /// Organized width×height cloud in C (z forward, x right, y down), metres. NaN x/y/z where
  /// there is no return; is_dense = false. Colour from `bgr` when rendered, else mid grey.
  std::shared_ptr<CloudXYZRGBA> cloud_C;
  /// CV_32FC1 depth along the optical axis as the sensor returns it, m; NaN = no return.
  cv::Mat depth_m;
  /// CV_32FC1 the ideal rendered depth (truth), m; NaN where nothing was hit.
  cv::Mat ideal_depth_m;
  /// CV_8UC1 sim::Dropout per pixel: 0 = return, else why the sensor returned nothing.
  cv::Mat dropout;
  /// CV_8UC1 scenes::SemanticClass per pixel (ideal, before any sensor effect); 0 = nothing hit.
  cv::Mat labels;
  /// CV_32SC1 MuJoCo geom id per pixel (ideal); -1 = nothing hit.
  cv::Mat geom_id;
  /// CV_8UC3 BGR colour image; empty when not rendered.
  cv::Mat bgr;

  std::shared_ptr<const scenes::SceneTruth> truth;
  std::string sensor;           ///< sensor profile name
  std::uint64_t sensor_seed = 0;
};

}  // namespace doorsim::sim
