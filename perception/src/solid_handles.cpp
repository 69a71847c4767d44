// Stage 5: non-specular handles — points standing on the door plane (thesis 5.2.4).
#include <algorithm>
#include <pcl/filters/extract_indices.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/common/transforms.h>
#include <pcl/surface/convex_hull.h>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

Eigen::Isometry3d plane_frame(const DoorPlane& plane, const Eigen::Vector3d& p_BG) {
  const Eigen::Vector3d n = plane.normal();
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d into = -n;
  const Eigen::Vector3d right = down.cross(into).normalized();
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  X_BF.linear().col(0) = right;
  X_BF.linear().col(1) = into.cross(right);  // = down for a vertical plane
  X_BF.linear().col(2) = into;
  X_BF.translation() = p_BG - plane.signed_distance(p_BG) * n;
  return X_BF;
}

int plane_support(const CloudB& voxels, const std::vector<int>& plane_inliers, const DoorPlane& plane,
                  const Eigen::Vector3d& p_B, double radius_m) {
  const Eigen::Vector3d foot = p_B - plane.signed_distance(p_B) * plane.normal();
  const double r2 = radius_m * radius_m;
  int n = 0;
  for (int i : plane_inliers) {
    if ((voxels[i].getVector3fMap().cast<double>() - foot).squaredNorm() <= r2) ++n;
  }
  return n;
}

std::vector<SolidCluster> find_solid_handles(const CloudB& voxels, const std::vector<int>& plane_inliers,
                                             const DoorPlane& plane, const Eigen::Vector3d& p_B_viewpoint,
                                             const DetectorParams& params) {
  std::vector<SolidCluster> out;
  if (!plane.found || plane_inliers.size() < 3) return out;
  // Hull and prism are computed in the plane's own frame F (plane z = 0), where the hull is a
  // plain 2-D problem: PCL's 2-D hull of a plane seen obliquely in B came out degenerate.
  const Eigen::Vector3d n = plane.normal();
  const Eigen::Vector3d anchor = voxels[plane_inliers.front()].getVector3fMap().cast<double>();
  const Eigen::Isometry3d X_FB = plane_frame(plane, anchor).inverse();
  const Eigen::Matrix4f T_FB = X_FB.matrix().cast<float>();
  auto cloud_F = std::make_shared<CloudB>();
  pcl::transformPointCloud(voxels, *cloud_F, T_FB);
  auto plane_F = std::make_shared<CloudB>();
  plane_F->reserve(plane_inliers.size());
  for (int i : plane_inliers) plane_F->push_back(PointB((*cloud_F)[i].x, (*cloud_F)[i].y, 0.0f));
  auto hull = std::make_shared<CloudB>();
  pcl::ConvexHull<PointB> chull;
  chull.setInputCloud(plane_F);
  chull.setDimension(2);
  chull.reconstruct(*hull);
  if (hull->size() < 3) return out;

  // The prism over the hull, towards the robot, from just above the plane.
  const Eigen::Vector3f v_F = (X_FB * p_B_viewpoint).cast<float>();
  pcl::PointIndices on_top;
  pcl::ExtractPolygonalPrismData<PointB> prism;
  prism.setInputCloud(cloud_F);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(params.prism_min_height_m, params.prism_max_height_m);
  prism.setViewPoint(v_F.x(), v_F.y(), v_F.z());
  prism.segment(on_top);
  auto above = std::make_shared<CloudB>();
  std::vector<int> above_index;
  for (int i : on_top.indices) {
    const Eigen::Vector3d p = voxels[i].getVector3fMap().cast<double>();
    const double h = plane.signed_distance(p);
    if (h >= params.prism_min_height_m && h <= params.prism_max_height_m) {
      above->push_back(voxels[i]);
      above_index.push_back(i);
    }
  }
  if (above->empty()) return out;

  auto tree = std::make_shared<pcl::search::KdTree<PointB>>();
  tree->setInputCloud(above);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<PointB> ec;
  ec.setClusterTolerance(params.cluster_tolerance_m);
  ec.setMinClusterSize(params.cluster_min_points);
  ec.setMaxClusterSize(params.cluster_max_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(above);
  ec.extract(clusters);

  for (const auto& c : clusters) {
    SolidCluster sc;
    sc.points_B = std::make_shared<CloudB>();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    double top = 0.0;
    std::vector<double> heights;  // off the plane, per point
    heights.reserve(c.indices.size());
    for (int i : c.indices) {
      sc.points_B->push_back((*above)[i]);
      sc.voxel_indices.push_back(above_index[i]);
      const Eigen::Vector3d p = (*above)[i].getVector3fMap().cast<double>();
      const Eigen::Vector3d f = X_FB * p;
      lo = lo.cwiseMin(f);
      hi = hi.cwiseMax(f);
      heights.push_back(plane.signed_distance(p));
      top = std::max(top, heights.back());
    }
    sc.extent_m = Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), top);
    const double size = std::max(sc.extent_m.x(), sc.extent_m.y());
    if (size < params.cluster_min_extent_m || size > params.cluster_max_extent_m) continue;
    if (sc.extent_m.y() > params.cluster_max_vertical_m) continue;
    // The grip: the cluster's outermost points (a lever's bar, a knob's ball, a bar's rail),
    // set back by about a bar radius towards the door. Outermost by a quantile of the heights, not
    // the highest point: a few mixed-depth pixels at an outline stand centimetres past the part.
    double grip_top = top;
    if (params.grip_top_quantile < 1.0) {
      std::vector<double> sorted = heights;
      const auto q = static_cast<std::ptrdiff_t>(params.grip_top_quantile * static_cast<double>(sorted.size() - 1));
      std::nth_element(sorted.begin(), sorted.begin() + q, sorted.end());
      grip_top = sorted[static_cast<std::size_t>(q)];
    }
    Eigen::Vector3d grip = Eigen::Vector3d::Zero();
    double grip_h = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < c.indices.size(); ++k) {
      const Eigen::Vector3d p = (*above)[c.indices[k]].getVector3fMap().cast<double>();
      const double h = heights[k];
      if (h < grip_top - params.grip_band_m || h > grip_top + params.grip_band_m / 2) continue;
      grip += p - h * n;
      grip_h += h;
      ++count;
    }
    grip /= count;
    grip_h /= count;
    sc.top_m = top;
    sc.p_BG = grip + std::max(params.prism_min_height_m, grip_h - params.grip_radius_m) * n;
    sc.support = plane_support(voxels, plane_inliers, plane, sc.p_BG, 0.06);
    out.push_back(sc);
  }
  return out;
}

}  // namespace doorsim::perception
