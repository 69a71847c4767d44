// Stage 4: the door plane — the dominant plane perpendicular to the ground (thesis 5.2.3).
#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

DoorPlane find_door_plane(const CloudB& voxels, const Eigen::Vector3d& p_B_viewpoint, const DetectorParams& params,
                          std::vector<int>* inliers_out) {
  DoorPlane plane;
  if (static_cast<int>(voxels.size()) < params.plane_min_inliers) return plane;
  // A plane parallel to the vertical axis is a plane whose normal is horizontal. PCL's RANSAC
  // is seeded with a constant (SACSegmentation's random = false), so the result is repeatable.
  pcl::SACSegmentation<PointB> seg(false);
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PARALLEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(params.plane_max_tilt_rad);
  seg.setDistanceThreshold(params.plane_distance_m);
  seg.setMaxIterations(params.plane_max_iterations);
  seg.setInputCloud(std::make_shared<CloudB>(voxels));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (static_cast<int>(inliers.indices.size()) < params.plane_min_inliers || coefficients.values.size() != 4) {
    return plane;
  }
  Eigen::Vector4d c(coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]);
  // Make the normal exactly horizontal (the door is vertical) and unit, then face the camera.
  Eigen::Vector3d n = c.head<3>();
  const double norm = n.norm();
  if (!(norm > 0)) return plane;
  n /= norm;
  double d = c[3] / norm;
  // Re-anchor after flattening: keep the plane through the inliers' centroid.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : inliers.indices) centroid += voxels[i].getVector3fMap().cast<double>();
  centroid /= static_cast<double>(inliers.indices.size());
  n.z() = 0.0;
  if (n.norm() < 0.5) return plane;
  n.normalize();
  d = -n.dot(centroid);
  if (n.dot(p_B_viewpoint) + d < 0) {
    n = -n;
    d = -d;
  }
  plane.found = true;
  plane.coefficients_B << n, d;
  plane.inliers = static_cast<int>(inliers.indices.size());
  if (inliers_out) *inliers_out = inliers.indices;
  return plane;
}

std::vector<DoorPlane> find_door_planes(const CloudB& voxels, const Eigen::Vector3d& p_B_viewpoint,
                                        const DetectorParams& params, std::vector<std::vector<int>>& inliers) {
  std::vector<DoorPlane> planes;
  inliers.clear();
  std::vector<int> remaining(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) remaining[i] = static_cast<int>(i);
  for (int attempt = 0; attempt < 2 * params.max_planes && static_cast<int>(planes.size()) < params.max_planes;
       ++attempt) {
    CloudB rest;
    rest.reserve(remaining.size());
    for (int i : remaining) rest.push_back(voxels[i]);
    std::vector<int> local;
    const DoorPlane plane = find_door_plane(rest, p_B_viewpoint, params, &local);
    if (!plane.found) break;
    std::vector<int> global;
    std::vector<bool> taken(remaining.size(), false);
    for (int i : local) {
      global.push_back(remaining[i]);
      taken[i] = true;
    }
    std::vector<int> next;
    for (std::size_t i = 0; i < remaining.size(); ++i) {
      if (!taken[i]) next.push_back(remaining[i]);
    }
    remaining.swap(next);
    // The noise tail of a plane already found (parallel, within two inlier distances) is that
    // plane, not a new one: drop its points and look again.
    bool repeat = false;
    for (const DoorPlane& other : planes) {
      const double cosine = std::abs(other.normal().dot(plane.normal()));
      const double offset = std::abs(other.coefficients_B[3] - plane.coefficients_B[3] * (other.normal().dot(plane.normal()) < 0 ? -1.0 : 1.0));
      repeat = repeat || (cosine > std::cos(3.0 * M_PI / 180.0) && offset < 2.0 * params.plane_distance_m);
    }
    if (repeat) continue;
    planes.push_back(plane);
    inliers.push_back(std::move(global));
  }
  return planes;
}

}  // namespace doorsim::perception
