#include "doorsim/sim/frame_source.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

#include "doorsim/robot_model/look_at.h"

namespace doorsim::sim {

Eigen::Vector3d aim_point(const scenes::SceneTruth& truth, HeadAim aim) {
  if (aim == HeadAim::kLookAtHandle && !truth.handles.empty()) return truth.handles.front().p_WG;
  if (truth.door.present) {
    const double s = truth.door.hinge_side == scenes::HingeSide::kLeft ? 1.0 : -1.0;
    return truth.door.X_WD * Eigen::Vector3d(0.0, s * truth.door.width_m / 2, truth.door.height_m / 2);
  }
  return {0.0, 0.0, 1.0};
}

robot_model::JointValues resolve_joints(const robot_model::ReemModel& robot,
                                        const scenes::SceneTruth& truth, const ViewRequest& view) {
  if (view.aim == HeadAim::kJoints) return view.joints;
  return robot_model::look_at(robot, view.X_WB, aim_point(truth, view.aim), view.joints).joints;
}

FrameSource::FrameSource(std::shared_ptr<const SceneModel> scene,
                         std::shared_ptr<const robot_model::ReemModel> robot, SensorProfile sensor)
    : scene_(scene),
      robot_(std::move(robot)),
      truth_(std::make_shared<scenes::SceneTruth>(scene->truth())),
      renderer_(scene),
      sensor_(std::move(sensor)) {}

Frame FrameSource::render(const ViewRequest& view) {
  Frame f;
  f.intrinsics = scene_->intrinsics();
  f.X_WB = view.X_WB;
  f.joints = resolve_joints(*robot_, *truth_, view);
  f.X_BC = robot_->X_BC(f.joints);  // checks the limits
  f.X_WC = f.X_WB * f.X_BC;
  RenderImages images = renderer_.render(f.X_WC, view.with_rgb);
  f.ideal_depth_m = images.depth_m;
  f.geom_id = images.geom_id;
  f.sensor = sensor_.profile().name;
  f.sensor_seed = view.sensor_seed;
  if (sensor_.is_ideal()) {
    f.depth_m = images.depth_m;
    f.dropout = cv::Mat(images.depth_m.size(), CV_8UC1);
    for (int r = 0; r < f.dropout.rows; ++r)
      for (int c = 0; c < f.dropout.cols; ++c)
        f.dropout.at<unsigned char>(r, c) = static_cast<unsigned char>(
            std::isfinite(images.depth_m.at<float>(r, c)) ? Dropout::kReturn : Dropout::kNoHit);
  } else {
    SensorOutput sensed = sensor_.apply(images, f.X_WC, renderer_, view.sensor_seed);
    f.depth_m = sensed.depth_m;
    f.dropout = sensed.dropout;
  }
  f.bgr = images.bgr;
  f.labels.create(f.geom_id.size(), CV_8UC1);
  for (int r = 0; r < f.geom_id.rows; ++r) {
    const int* id = f.geom_id.ptr<int>(r);
    unsigned char* label = f.labels.ptr<unsigned char>(r);
    for (int c = 0; c < f.geom_id.cols; ++c) label[c] = static_cast<unsigned char>(scene_->geom_class(id[c]));
  }
  f.cloud_C = make_cloud(f.depth_m, f.bgr, f.intrinsics);
  f.truth = truth_;
  return f;
}

std::shared_ptr<CloudXYZRGBA> make_cloud(const cv::Mat& depth_m, const cv::Mat& bgr,
                                         const robot_model::CameraIntrinsics& k) {
  auto cloud = std::make_shared<CloudXYZRGBA>(depth_m.cols, depth_m.rows);
  cloud->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool colour = !bgr.empty();
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    const unsigned char* c = colour ? bgr.ptr<unsigned char>(v) : nullptr;
    for (int u = 0; u < depth_m.cols; ++u) {
      pcl::PointXYZRGBA& p = (*cloud)(u, v);
      if (std::isfinite(z[u])) {
        p.x = static_cast<float>((u - k.cx) / k.fx * z[u]);
        p.y = static_cast<float>((v - k.cy) / k.fy * z[u]);
        p.z = z[u];
      } else {
        p.x = p.y = p.z = nan;
      }
      if (colour) {
        p.b = c[3 * u];
        p.g = c[3 * u + 1];
        p.r = c[3 * u + 2];
      } else {
        p.r = p.g = p.b = 128;
      }
      p.a = 255;
    }
  }
  return cloud;
}

}  // namespace doorsim::sim
