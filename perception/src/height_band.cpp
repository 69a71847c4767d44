// Stages 1–3: transform to the base frame, height pass-through, voxel grid.
#include <pcl/filters/voxel_grid.h>

#include <cmath>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

HeightBand height_band(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud_C, const Eigen::Isometry3d& X_BC,
                       double min_height_m, double max_height_m) {
  HeightBand band;
  band.points_B = std::make_shared<CloudB>();
  const Eigen::Matrix3f R = X_BC.linear().cast<float>();
  const Eigen::Vector3f t = X_BC.translation().cast<float>();
  const float lo = static_cast<float>(min_height_m), hi = static_cast<float>(max_height_m);
  band.points_B->reserve(cloud_C.size() / 3);
  band.source_index.reserve(cloud_C.size() / 3);
  for (std::size_t i = 0; i < cloud_C.size(); ++i) {
    const auto& p = cloud_C[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    // Height first: one row of the rotation decides whether the point is kept at all.
    const float z = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z + t.z();
    if (z < lo || z > hi) continue;
    PointB q;
    q.x = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z + t.x();
    q.y = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z + t.y();
    q.z = z;
    band.points_B->push_back(q);
    band.source_index.push_back(static_cast<int>(i));
  }
  band.points_B->width = static_cast<std::uint32_t>(band.points_B->size());
  band.points_B->height = 1;
  band.points_B->is_dense = true;
  return band;
}

CloudB::Ptr voxel_downsample(const CloudB& points, double leaf_m) {
  auto out = std::make_shared<CloudB>();
  if (points.empty()) return out;
  pcl::VoxelGrid<PointB> grid;
  grid.setInputCloud(std::make_shared<CloudB>(points));
  const float leaf = static_cast<float>(leaf_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*out);
  return out;
}

}  // namespace doorsim::perception
