#pragma once
// FrameSource: one worker's rendering pipeline for one scene — a Renderer plus the robot model —
// turning a robot pose into a Frame. Create one per thread; they share the SceneModel.
#include <memory>

#include "doorsim/robot_model/reem_model.h"
#include "doorsim/sim/frame.h"
#include "doorsim/sim/renderer.h"
#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {

/// How the head is aimed for a view.
enum class HeadAim {
  kJoints,           ///< use the given head joint values
  kLookAtHandle,     ///< aim at the first handle's grasp point (door centre when there is none)
  kLookAtDoorCentre, ///< aim at the centre of the door leaf's face (wall centre at 1 m without a door)
};

struct ViewRequest {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  robot_model::JointValues joints;  ///< torso always; head too with HeadAim::kJoints
  HeadAim aim = HeadAim::kJoints;
  bool with_rgb = false;
  std::uint64_t sensor_seed = 0;  ///< seeds every random draw of the sensor model
};

/// Point the head aims at for kLookAtHandle / kLookAtDoorCentre.
Eigen::Vector3d aim_point(const scenes::SceneTruth& truth, HeadAim aim);

/// Joint values for a view: the head solved by look-at where asked (clamped to its limits).
robot_model::JointValues resolve_joints(const robot_model::ReemModel& robot,
                                        const scenes::SceneTruth& truth, const ViewRequest& view);

class FrameSource {
 public:
  /// `sensor` turns ideal renders into sensor frames (the ideal profile leaves them unchanged).
  FrameSource(std::shared_ptr<const SceneModel> scene, std::shared_ptr<const robot_model::ReemModel> robot,
              SensorProfile sensor = {});

  /// Renders the view, applies the sensor model and assembles the Frame (truth, labels and
  /// ideal_depth_m stay ideal). Joint values outside limits are an InputError.
  Frame render(const ViewRequest& view);

  const SceneModel& scene() const { return *scene_; }
  Renderer& renderer() { return renderer_; }

 private:
  std::shared_ptr<const SceneModel> scene_;
  std::shared_ptr<const robot_model::ReemModel> robot_;
  std::shared_ptr<const scenes::SceneTruth> truth_;
  Renderer renderer_;
  SensorModel sensor_;
};

/// Builds the organized cloud in C from a depth image (NaN = no return) and optional BGR colour.
std::shared_ptr<CloudXYZRGBA> make_cloud(const cv::Mat& depth_m, const cv::Mat& bgr,
                                         const robot_model::CameraIntrinsics& intrinsics);

}  // namespace doorsim::sim
