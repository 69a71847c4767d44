#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "doorsim/core/yaml_node.h"
#include "doorsim/perception/detector_params.h"

namespace doorsim::perception {

DetectorParams load_detector_params(const std::filesystem::path& file) {
  DetectorParams p;
  const YamlNode root = YamlNode::load_file(file);
  if (!root.is_map()) root.fail("detector parameters must be a YAML map");
  struct Number {
    const char* key;
    double* value;
    double lo, hi, to_si;  // to_si converts the YAML unit (degrees) to the field's (rad)
  };
  constexpr double kDeg = M_PI / 180.0;
  const std::vector<Number> numbers = {
      {"min_height_m", &p.min_height_m, 0.0, 3.0, 1.0},
      {"max_height_m", &p.max_height_m, 0.0, 3.0, 1.0},
      {"voxel_m", &p.voxel_m, 0.002, 0.05, 1.0},
      {"plane_distance_m", &p.plane_distance_m, 0.002, 0.1, 1.0},
      {"plane_max_tilt_deg", &p.plane_max_tilt_rad, 0.5, 45.0, kDeg},
      {"prism_min_height_m", &p.prism_min_height_m, 0.0, 0.1, 1.0},
      {"prism_max_height_m", &p.prism_max_height_m, 0.01, 0.5, 1.0},
      {"cluster_tolerance_m", &p.cluster_tolerance_m, 0.002, 0.1, 1.0},
      {"cluster_min_extent_m", &p.cluster_min_extent_m, 0.0, 1.0, 1.0},
      {"cluster_max_extent_m", &p.cluster_max_extent_m, 0.01, 2.0, 1.0},
      {"cluster_max_vertical_m", &p.cluster_max_vertical_m, 0.01, 3.0, 1.0},
      {"grip_band_m", &p.grip_band_m, 0.001, 0.1, 1.0},
      {"grip_radius_m", &p.grip_radius_m, 0.0, 0.05, 1.0},
      {"solid_overlap_fraction", &p.solid_overlap_fraction, 0.0, 1.0, 1.0},
      {"grip_top_quantile", &p.grip_top_quantile, 0.5, 1.0, 1.0},
      {"hole_min_extent_m", &p.hole_min_extent_m, 0.0, 1.0, 1.0},
      {"hole_max_extent_m", &p.hole_max_extent_m, 0.01, 2.0, 1.0},
      {"hole_ring_plane_fraction", &p.hole_ring_plane_fraction, 0.0, 1.0, 1.0},
      {"hole_split_width_m", &p.hole_split_width_m, 0.0, 1.0, 1.0},
      {"hole_split_min_width_m", &p.hole_split_min_width_m, 0.0, 0.2, 1.0},
      {"hole_split_thin_m", &p.hole_split_thin_m, 0.0, 0.2, 1.0},
      {"knob_top_min_width_m", &p.knob_top_min_width_m, 0.0, 0.2, 1.0},
      {"top_layer_m", &p.top_layer_m, 0.002, 0.1, 1.0},
      {"grasp_offset_m", &p.grasp_offset_m, 0.0, 0.2, 1.0},
      {"specular_parallax_shift", &p.specular_parallax_shift, 0.0, 2.0, 1.0},
      {"merge_distance_m", &p.merge_distance_m, 0.0, 0.5, 1.0},
      {"side_canny_low", &p.side_canny_low, 1.0, 500.0, 1.0},
      {"side_canny_high", &p.side_canny_high, 1.0, 1000.0, 1.0},
      {"side_min_line_m", &p.side_min_line_m, 0.01, 2.0, 1.0},
      {"side_max_line_tilt_deg", &p.side_max_line_tilt_rad, 0.5, 45.0, kDeg},
      {"side_max_edge_distance_m", &p.side_max_edge_distance_m, 0.02, 2.0, 1.0},
      {"door_edge_max_distance_m", &p.door_edge_max_distance_m, 0.02, 2.0, 1.0},
      {"knob_max_edge_distance_m", &p.knob_max_edge_distance_m, 0.0, 2.0, 1.0},
      {"door_opening_tolerance_m", &p.door_opening_tolerance_m, 0.0, 2.0, 1.0},
      {"one_handle_type0_lead_m", &p.one_handle_type0_lead_m, 0.0, 2.0, 1.0},
      {"side_min_step_m", &p.side_min_step_m, 0.002, 0.2, 1.0},
      {"image_scale_m_per_px", &p.image_scale_m_per_px, 0.0005, 0.01, 1.0},
      {"image_plane_band_m", &p.image_plane_band_m, 0.001, 0.1, 1.0},
      {"shadow_fill_width_m", &p.shadow_fill_width_m, 0.0, 1.0, 1.0},
      {"knob_min_width_m", &p.knob_min_width_m, 0.0, 0.5, 1.0},
      {"knob_max_width_m", &p.knob_max_width_m, 0.01, 2.0, 1.0},
      {"knob_max_height_m", &p.knob_max_height_m, 0.01, 2.0, 1.0},
      {"specular_knob_min_length_m", &p.specular_knob_min_length_m, 0.0, 2.0, 1.0},
      {"hole_glint_min_height_m", &p.hole_glint_min_height_m, 0.0, 0.5, 1.0},
      {"hole_glint_max_height_m", &p.hole_glint_max_height_m, 0.0, 1.0, 1.0},
      {"lever_min_width_m", &p.lever_min_width_m, 0.0, 2.0, 1.0},
      {"bar_min_height_m", &p.bar_min_height_m, 0.0, 2.0, 1.0},
      {"handle_min_depth_m", &p.handle_min_depth_m, 0.0, 0.5, 1.0},
      {"max_range_m", &p.max_range_m, 0.3, 20.0, 1.0},
      {"envelope_min_height_m", &p.envelope_min_height_m, 0.0, 3.0, 1.0},
      {"envelope_max_height_m", &p.envelope_max_height_m, 0.0, 3.0, 1.0},
      {"pose_angle_uncertainty_deg", &p.pose_angle_uncertainty_rad, 0.0, 20.0, kDeg},
      {"pose_offset_uncertainty_m", &p.pose_offset_uncertainty_m, 0.0, 0.5, 1.0},
  };
  struct Integer {
    const char* key;
    int* value;
    int lo, hi;
  };
  const std::vector<Integer> integers = {
      {"plane_min_inliers", &p.plane_min_inliers, 3, 100000},
      {"plane_max_iterations", &p.plane_max_iterations, 10, 100000},
      {"max_planes", &p.max_planes, 1, 10},
      {"cluster_min_points", &p.cluster_min_points, 1, 100000},
      {"cluster_max_points", &p.cluster_max_points, 1, 1000000},
      {"hole_min_pixels", &p.hole_min_pixels, 1, 100000},
      {"knob_hole_min_glint_px", &p.knob_hole_min_glint_px, 0, 10000},
      {"speckle_open_px", &p.speckle_open_px, 0, 15},
      {"merge_margin_px", &p.merge_margin_px, 0, 100},
      {"border_margin_px", &p.border_margin_px, 0, 100},
      {"side_hough_threshold", &p.side_hough_threshold, 1, 1000},
      {"image_size_px", &p.image_size_px, 16, 1024},
  };
  std::vector<std::string> keys = {"border_gate", "detect_specular", "door_opening_gate", "extra_images", "geometry_gate", "height_image", "images_for_unclassified",
                                   "one_handle_counts_unsure", "one_handle_per_door", "operating_envelope", "require_door_edge", "solid_overlap_across_planes"};
  for (const auto& n : numbers) keys.push_back(n.key);
  for (const auto& n : integers) keys.push_back(n.key);
  root.allow_only(keys);
  for (const auto& n : numbers) {
    if (root.has(n.key)) *n.value = root.number(n.key, n.lo, n.hi) * n.to_si;
  }
  for (const auto& n : integers) *n.value = root.integer_or(n.key, *n.value, n.lo, n.hi);
  p.detect_specular = root.boolean_or("detect_specular", p.detect_specular);
  p.extra_images = root.boolean_or("extra_images", p.extra_images);
  p.height_image = root.boolean_or("height_image", p.height_image);
  p.geometry_gate = root.boolean_or("geometry_gate", p.geometry_gate);
  p.images_for_unclassified = root.boolean_or("images_for_unclassified", p.images_for_unclassified);
  p.operating_envelope = root.boolean_or("operating_envelope", p.operating_envelope);
  p.require_door_edge = root.boolean_or("require_door_edge", p.require_door_edge);
  p.border_gate = root.boolean_or("border_gate", p.border_gate);
  p.one_handle_per_door = root.boolean_or("one_handle_per_door", p.one_handle_per_door);
  p.one_handle_counts_unsure = root.boolean_or("one_handle_counts_unsure", p.one_handle_counts_unsure);
  p.door_opening_gate = root.boolean_or("door_opening_gate", p.door_opening_gate);
  p.solid_overlap_across_planes = root.boolean_or("solid_overlap_across_planes", p.solid_overlap_across_planes);
  if (p.envelope_max_height_m <= p.envelope_min_height_m) root.fail_key("envelope_max_height_m", "must exceed envelope_min_height_m");
  if (p.hole_glint_max_height_m <= p.hole_glint_min_height_m) {
    root.fail_key("hole_glint_max_height_m", "must exceed hole_glint_min_height_m");
  }
  if (p.knob_max_width_m <= p.knob_min_width_m) root.fail_key("knob_max_width_m", "must exceed knob_min_width_m");
  if (p.knob_max_height_m <= p.knob_min_width_m) root.fail_key("knob_max_height_m", "must exceed knob_min_width_m");
  if (p.door_edge_max_distance_m > p.side_max_edge_distance_m) {
    root.fail_key("door_edge_max_distance_m", "must not exceed side_max_edge_distance_m (the side estimator looks no farther)");
  }
  if (p.max_height_m <= p.min_height_m) root.fail_key("max_height_m", "must exceed min_height_m");
  if (p.prism_max_height_m <= p.prism_min_height_m) root.fail_key("prism_max_height_m", "must exceed prism_min_height_m");
  if (p.cluster_max_extent_m <= p.cluster_min_extent_m) root.fail_key("cluster_max_extent_m", "must exceed cluster_min_extent_m");
  return p;
}

}  // namespace doorsim::perception
