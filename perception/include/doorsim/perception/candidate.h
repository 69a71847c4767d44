#pragma once
// What the detector reports: candidate handles in the robot base frame B.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <limits>
#include <string>
#include <vector>

namespace doorsim::perception {

enum class CandidateKind { kSolid, kSpecular };
/// Side of the door's vertical centre line the handle is on, as seen from the robot.
enum class HandleSide { kLeft, kRight, kUnknown };

std::string to_string(CandidateKind kind);
std::string to_string(HandleSide side);

/// The door plane in B: n·p + d = 0 with n a unit, horizontal normal pointing towards the robot.
struct DoorPlane {
  bool found = false;
  Eigen::Vector4d coefficients_B = Eigen::Vector4d::Zero();
  int inliers = 0;  ///< voxels within plane_distance_m
  Eigen::Vector3d normal() const { return coefficients_B.head<3>(); }
  double signed_distance(const Eigen::Vector3d& p_B) const { return coefficients_B.head<3>().dot(p_B) + coefficients_B[3]; }
};

struct Candidate {
  CandidateKind kind = CandidateKind::kSolid;
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();  ///< grasp point in B, m
  HandleSide side = HandleSide::kUnknown;
  /// Along the plane, from the grasp point to the door edge that decided `side`, m; NaN if none.
  double edge_distance_m = std::numeric_limits<double>::quiet_NaN();
  /// CV_8UC1 image_size_px², fixed metric scale, centred on the grasp point, seen along the door
  /// normal (x right, y down as the robot sees it): 0 (black) where door-plane points are, 255
  /// (white) where there is no data — holes, the removed handle, shadows.
  cv::Mat shadow_image;
  cv::Mat height_image;  ///< optional: height above the plane, 0 = plane … 255 = the candidate's top
  cv::Mat hole_image;    ///< optional: 255 where the sensor returned nothing, else 0
  cv::Rect pixel_box;    ///< in the input image (organized clouds); empty otherwise
  /// Solid candidates of organized clouds: the pixel box comes within border_margin_px of the
  /// image's border, so the candidate runs out of view and its extent is a lower bound.
  bool cut_by_image_border = false;
  int point_count = 0;   ///< cluster voxels (solid)
  int pixel_count = 0;   ///< hole pixels (specular)
  /// Specular candidates: returns inside the hole's convex hull that lie hole_glint_min_height_m
  /// to hole_glint_max_height_m in front of its plane (a convex chrome knob's glint:
  /// knob_hole_min_glint_px). -1: not measured (solid candidates).
  int glint_px = -1;
  double height_above_plane_m = 0.0;  ///< cluster's top (solid), grasp offset (specular)
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  ///< in-plane width, height, and depth off the plane
  /// Solid candidates of organized clouds: the in-plane width and height of the cluster's
  /// outermost layer (top_layer_m; stages.h top_layer_extent_m). Zero: not measured.
  Eigen::Vector2d top_extent_m = Eigen::Vector2d::Zero();
  DoorPlane plane;     ///< the vertical plane the candidate stands on (or is a hole in)
  int plane_index = 0; ///< into Detection::planes
  /// With the geometry gate on: why the candidate cannot be a handle of either type (its size is
  /// neither a knob's nor a lever's or bar's, handle_geometry.h). Such a candidate gets no images
  /// and is never classified (it could only be answered Type 0 or "unsure"). Empty otherwise.
  std::string implausible;
  /// Empty inside the detector's operating envelope (operating_envelope.h); otherwise why not,
  /// e.g. "3.41 m from the camera > max_range_m 2.50 m". Such a candidate is never accepted.
  std::string out_of_envelope;
};

/// How long each stage took, ms (for the benchmark and for --verbose).
struct StageTimes {
  double transform_filter = 0, voxel = 0, plane = 0, solid = 0, specular = 0, side = 0, images = 0, total = 0;
};

struct Detection {
  std::vector<Candidate> candidates;
  /// The vertical planes found, most inliers first: the door and the walls beside it (a door is
  /// usually recessed a little from its wall, so they are separate planes).
  std::vector<DoorPlane> planes;
  DoorPlane plane;  ///< planes[0], or not found
  bool organized = false;
  bool specular_skipped = false;  ///< no image geometry (unorganized cloud)
  std::vector<std::string> notes;  ///< why a stage was skipped, for the user
  StageTimes times;
};

}  // namespace doorsim::perception
