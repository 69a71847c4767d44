#pragma once
// The handle detector (thesis chapter 5): an organized (or not) cloud in the camera frame C and
// the camera pose X_BC in the robot base in, candidate handles in B out. It knows nothing of the
// simulator: the same code runs on a real robot's cloud or a PCD file.
#include <Eigen/Geometry>
#include <optional>

#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/robot_model/camera_intrinsics.h"

#include "doorsim/core/pcl_fwd.h"

namespace doorsim::perception {

using CloudC = CloudXYZRGBA;  ///< points in the camera frame C

class HandleDetector {
 public:
  explicit HandleDetector(DetectorParams params = {});
  const DetectorParams& params() const { return params_; }
  /// Change the height band at run time (thesis 5.2.2).
  void set_height_band(double min_height_m, double max_height_m);

  /// Runs every stage. `intrinsics` gives the image geometry of an organized cloud; without it
  /// they are estimated from the cloud itself. Specular detection and side estimation need an
  /// organized cloud: for an unorganized one they are skipped and a note says so.
  Detection detect(const CloudC& cloud_C, const Eigen::Isometry3d& X_BC,
                   const std::optional<robot_model::CameraIntrinsics>& intrinsics = std::nullopt) const;

 private:
  DetectorParams params_;
};

}  // namespace doorsim::perception
