#pragma once
// The benchmarks' typical sensor frame: a chrome lever with a deadbolt, a card reader and a sign
// beside it, 1.1 m away, head on the handle, xtion sensor, seed 7.
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_source.h"

namespace doorsim::bench {

inline const sim::Frame& typical_frame() {
  static const sim::Frame f = [] {
    auto scene = sim::SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene("hotel_lever_chrome")),
                                          robot_model::CameraIntrinsics::xtion());
    auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
    sim::FrameSource source(scene, robot, sim::load_sensor_profile("xtion"));
    sim::ViewRequest view;
    view.X_WB = robot_model::base_pose({1.1, 0.0, 0.3});
    view.aim = sim::HeadAim::kLookAtHandle;
    view.sensor_seed = 7;
    return source.render(view);
  }();
  return f;
}

}  // namespace doorsim::bench
