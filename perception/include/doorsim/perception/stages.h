#pragma once
// The detector's stages, each a function that can be tested alone (thesis chapter 5). This header
// pulls in PCL: include it only where the stages are used (perception sources and its tests).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::perception {

using PointB = pcl::PointXYZ;
using CloudB = pcl::PointCloud<PointB>;

/// Stages 1–2: the points of the cloud whose height in B lies in [min, max], transformed to B
/// (only the kept points are transformed). `source_index[i]` is the index of points_B[i] in the
/// input cloud (its pixel, for an organized cloud).
struct HeightBand {
  CloudB::Ptr points_B;
  std::vector<int> source_index;
};
HeightBand height_band(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud_C, const Eigen::Isometry3d& X_BC,
                       double min_height_m, double max_height_m);

/// Stage 3: voxel-grid down-sampling (centroid per voxel).
CloudB::Ptr voxel_downsample(const CloudB& points, double leaf_m);

/// Stage 4: the dominant plane whose normal is horizontal (within plane_max_tilt_rad), by RANSAC;
/// its normal is oriented towards `p_B_viewpoint` (the camera). `inliers` indexes `voxels`.
DoorPlane find_door_plane(const CloudB& voxels, const Eigen::Vector3d& p_B_viewpoint, const DetectorParams& params,
                          std::vector<int>* inliers = nullptr);

/// Stage 4, repeated: up to max_planes vertical planes, each found among the points the previous
/// ones did not take (the door, then the wall beside it, …). inliers[i] indexes `voxels`.
std::vector<DoorPlane> find_door_planes(const CloudB& voxels, const Eigen::Vector3d& p_B_viewpoint,
                                        const DetectorParams& params, std::vector<std::vector<int>>& inliers);

/// Stage 5: clusters standing on the plane towards the robot (convex hull of the plane's inliers,
/// polygonal prism, minus the plane, Euclidean clustering, size filter).
struct SolidCluster {
  CloudB::Ptr points_B;
  std::vector<int> voxel_indices;  ///< into the voxel cloud
  int support = 0;  ///< plane inliers behind the cluster (see plane_support)
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  ///< in-plane width, height; depth off the plane
  double top_m = 0.0;                                  ///< highest point above the plane
};
std::vector<SolidCluster> find_solid_handles(const CloudB& voxels, const std::vector<int>& plane_inliers,
                                             const DoorPlane& plane, const Eigen::Vector3d& p_B_viewpoint,
                                             const DetectorParams& params);

/// One object in two clusters: per cluster of `solids` (a cluster and the index of its plane in
/// `planes`), whether it is the hidden part of another — their footprints on the plane share
/// solid_overlap_fraction of the smaller, and the other stands farther off that plane. The plane
/// is the other's (and each top off its own plane). With solid_overlap_across_planes, for a
/// cluster over another plane than the other's, also the cluster's own: both tops off it, the
/// other's within prism_max_height_m, and the fraction of the other's footprint.
std::vector<bool> clusters_behind_others(const std::vector<std::pair<SolidCluster, int>>& solids,
                                         const std::vector<DoorPlane>& planes, const DetectorParams& params);

/// How many of a plane's inlier voxels lie within `radius_m` (along the plane) of the foot of p_B:
/// a handle stands on the plane that is actually behind it.
int plane_support(const CloudB& voxels, const std::vector<int>& plane_inliers, const DoorPlane& plane,
                  const Eigen::Vector3d& p_B, double radius_m);

/// Image geometry shared by the image stages: the organized cloud's pixels and their points in B.
struct ImageView {
  const pcl::PointCloud<pcl::PointXYZRGBA>* cloud_C = nullptr;
  robot_model::CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  bool valid(int u, int v) const;
  /// Point of pixel (u, v) in B (the pixel must be valid).
  Eigen::Vector3d point_B(int u, int v) const;
  /// Where the camera ray through (u, v) meets the plane n·p + d = offset, in B; nullopt if it
  /// does not (parallel, or behind the camera).
  std::optional<Eigen::Vector3d> ray_plane_B(double u, double v, const DoorPlane& plane, double offset_m) const;
  /// Pixel of a point in B; nullopt behind the camera.
  std::optional<Eigen::Vector2d> pixel_of(const Eigen::Vector3d& p_B) const;
};

/// Stage 6: holes in a door plane — pixels without returns, mostly ringed by pixels of one plane —
/// of handle size; the grasp point is where the ray through the hole's hull centroid meets the
/// plane grasp_offset_m in front of that plane.
struct HoleCluster {
  std::vector<cv::Point> pixels;
  cv::Rect box;
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();  ///< grasp point (after the parallax shift)
  /// Where the ray through the hole's centroid meets the grasp plane, unshifted: what the merge
  /// with solid candidates compares (a solid handle's shadow hole is not behind a rose).
  Eigen::Vector3d p_BG_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  int plane_index = 0;
  int glint_px = 0;  ///< Candidate::glint_px
};
/// The view's pixels without returns (`mask`, CV_8UC1, 255 = none), opened with a
/// speckle_open_px square when that is more than 1, and its 8-connected regions (`labels`
/// CV_32S, `stats` as cv::connectedComponentsWithStats gives them, `count` including label 0).
struct NoReturns {
  cv::Mat mask, labels, stats;
  int count = 0;
};
NoReturns no_returns(const ImageView& view, const DetectorParams& params);

/// `plane_labels` (CV_8UC1, i + 1 = a pixel of planes[i], 0 = none) is produced on the way.
/// `regions`: the view's no_returns when the caller has them (else computed here).
std::vector<HoleCluster> find_specular_handles(const ImageView& view, const std::vector<DoorPlane>& planes,
                                               const DetectorParams& params, cv::Mat& plane_labels,
                                               const NoReturns* regions = nullptr);

/// Stage 7: which side of the door a candidate is on: the side of the door edge nearest to it.
/// Door edges come from two sources. First, walking along the plane from the candidate, the first
/// place where another surface appears at the candidate's height (the wall a door is recessed
/// from, its casing, the jamb): a door edge is where the door meets something that is not door.
/// Occluded or unseen stretches hold no points at all, so they are never mistaken for an edge.
/// Second, where that finds nothing (a flush door), near-vertical Canny + Hough lines in the
/// image of distances to the plane (the thesis's method; needs an organized cloud).
/// The handle's side and the distance from its grasp point, along the plane, to the door edge
/// that decided it (NaN when none was found within side_max_edge_distance_m).
struct SideEstimate {
  HandleSide side = HandleSide::kUnknown;
  double edge_distance_m = std::numeric_limits<double>::quiet_NaN();
};

class SideEstimator {
 public:
  SideEstimator(const ImageView* view, const CloudB& voxels, const std::vector<int>& plane_inliers,
                const DoorPlane& plane, const DetectorParams& params);
  /// `half_width_m`: the candidate's own half extent along the plane (what it occludes).
  SideEstimate side_of(const Eigen::Vector3d& p_BG, double half_width_m) const;

 private:
  /// Canny + Hough, run only the first time a candidate needs it.
  void find_lines() const;
  std::optional<ImageView> view_;
  mutable bool lines_done_ = false;
  mutable std::vector<double> edge_offsets_m_;  ///< each line's in-plane horizontal position (+ = robot's right)
  mutable std::vector<std::pair<double, double>> edge_heights_m_;
  DoorPlane plane_;
  Eigen::Vector3d right_B_ = Eigen::Vector3d::Zero();
  const DetectorParams& params_;
  // Plane inliers on a 1 cm grid in plane coordinates (horizontal = right, vertical = z).
  // Voxels that are not this plane (walls, casing, jambs) on a 1 cm grid in plane coordinates
  // (horizontal = right, vertical = z).
  bool other_structure(int h, int v) const;
  std::vector<char> grid_;
  int h0_ = 0, v0_ = 0, nh_ = 0, nv_ = 0;
};

/// The door-plane frame of a candidate: origin on the plane below the grasp point, x to the
/// robot's right along the plane, y down, z into the door (−n).
Eigen::Isometry3d plane_frame(const DoorPlane& plane, const Eigen::Vector3d& p_BG);

/// A solid candidate's outermost layer (organized clouds): the in-plane extent (width, height; m)
/// of the pixels of `box` (grown by `margin_m` at the grasp point's range: the box spans voxel
/// centroids) standing within `layer_m` of its top, 5th to 95th percentile, at the image's full
/// resolution (the clusters are of 1 cm voxels). A knob's outermost part is its ball or grip,
/// about as wide as tall; a deadbolt thumbturn's is its blade, 0.5–2 cm across. Zero when fewer
/// than 4 pixels lie in the layer.
Eigen::Vector2d top_layer_extent_m(const ImageView& view, const DoorPlane& plane, const Eigen::Vector3d& p_BG,
                                   const cv::Rect& box, double top_m, double layer_m, double margin_m);

/// Stage 8: the shadow image (and, when asked, the depth-height and hole images) of a candidate
/// from the points of the unmodified cloud.
struct CandidateImages {
  cv::Mat shadow, height, hole;
};
/// `patches` (optional, CV_8UC1 of the view's size): pixels without returns painted as door.
CandidateImages candidate_images(const ImageView* view, const CloudB* unorganized_B, const DoorPlane& plane,
                                 const Eigen::Vector3d& p_BG, double top_m, const DetectorParams& params,
                                 const cv::Mat* patches = nullptr);

/// The reflective patches of a view (DetectorParams::shadow_fill_width_m): 255 where a pixel
/// without returns belongs to one; all 0 when the option is off or `plane_labels` is empty.
/// `regions`: the view's no_returns when the caller has them (else computed here).
cv::Mat reflective_patches(const ImageView& view, const cv::Mat& plane_labels, const DetectorParams& params,
                           const NoReturns* regions = nullptr);

/// The image geometry of an organized cloud, fitted from its points (u = fx·x/z + cx, v = fy·y/z + cy);
/// nullopt when the cloud is not organized or too few points fit a pinhole model within 1 px.
std::optional<robot_model::CameraIntrinsics> estimate_intrinsics(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud_C);

}  // namespace doorsim::perception
