#include "doorsim/perception/handle_detector.h"

#include <Eigen/Geometry>
#include <chrono>

#include "doorsim/perception/handle_geometry.h"
#include "doorsim/perception/operating_envelope.h"
#include "doorsim/perception/stages.h"

namespace doorsim::perception {
namespace {

class Stopwatch {
 public:
  /// Milliseconds since the last lap (or since construction).
  double lap_ms() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }
  /// Milliseconds since construction.
  double total_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

// The pixels a cluster covers, as a box inside the image.
cv::Rect pixel_box_of(const ImageView& view, const CloudB& points_B) {
  cv::Rect box;
  for (const auto& q : points_B) {
    const auto px = view.pixel_of(q.getVector3fMap().cast<double>());
    if (!px) continue;
    const cv::Rect one(static_cast<int>(px->x()), static_cast<int>(px->y()), 1, 1);
    box = box.empty() ? one : (box | one);
  }
  return box & cv::Rect(0, 0, view.intrinsics.width, view.intrinsics.height);
}

}  // namespace

std::string to_string(CandidateKind kind) { return kind == CandidateKind::kSolid ? "solid" : "specular"; }
std::string to_string(HandleSide side) {
  return side == HandleSide::kLeft ? "left" : (side == HandleSide::kRight ? "right" : "unknown");
}

HandleDetector::HandleDetector(DetectorParams params) : params_(params) {}

void HandleDetector::set_height_band(double min_height_m, double max_height_m) {
  params_.min_height_m = min_height_m;
  params_.max_height_m = max_height_m;
  // Where the handles are said to be is also where the envelope keeps them.
  params_.envelope_min_height_m = min_height_m;
  params_.envelope_max_height_m = max_height_m;
}

Detection HandleDetector::detect(const CloudC& cloud_C, const Eigen::Isometry3d& X_BC,
                                 const std::optional<robot_model::CameraIntrinsics>& intrinsics) const {
  const DetectorParams& p = params_;
  Detection det;
  Stopwatch clock;
  det.organized = cloud_C.height > 1 && cloud_C.size() == static_cast<std::size_t>(cloud_C.width) * cloud_C.height;

  const HeightBand band = height_band(cloud_C, X_BC, p.min_height_m, p.max_height_m);
  det.times.transform_filter = clock.lap_ms();
  const CloudB::Ptr voxels = voxel_downsample(*band.points_B, p.voxel_m);
  det.times.voxel = clock.lap_ms();
  const Eigen::Vector3d p_BC = X_BC.translation();
  std::vector<std::vector<int>> inliers;
  det.planes = find_door_planes(*voxels, p_BC, p, inliers);
  det.times.plane = clock.lap_ms();
  if (det.planes.empty()) {
    det.notes.push_back("no vertical plane with enough points in the height band: no door, no candidates");
    det.times.total = clock.total_ms();
    return det;
  }
  det.plane = det.planes.front();

  std::optional<ImageView> view;
  if (det.organized) {
    std::optional<robot_model::CameraIntrinsics> k = intrinsics;
    if (!k) k = estimate_intrinsics(cloud_C);
    if (k && k->width == static_cast<int>(cloud_C.width) && k->height == static_cast<int>(cloud_C.height)) {
      view = ImageView{&cloud_C, *k, X_BC};
    } else {
      det.notes.push_back("organized cloud without a pinhole image geometry: specular detection and side estimation skipped");
    }
  } else {
    det.notes.push_back("unorganized cloud: specular detection and side estimation need an organized cloud, skipped");
  }

  // Solid candidates over each plane. A cluster found over two planes (a handle over both the
  // door and a wall whose hull spans the door) is kept once, with the plane that is actually
  // behind it: the one with the most inliers around its foot.
  // Greedy by support: a cluster sharing voxels with (or standing within merge_distance_m of) a
  // better-supported one is the same object seen over another plane.
  std::vector<std::pair<SolidCluster, int>> found;
  for (std::size_t k = 0; k < det.planes.size(); ++k) {
    for (SolidCluster& s : find_solid_handles(*voxels, inliers[k], det.planes[k], p_BC, p)) {
      if (s.support >= p.cluster_min_points) found.emplace_back(std::move(s), static_cast<int>(k));
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first.support > b.first.support; });
  std::vector<std::pair<SolidCluster, int>> solids;
  std::vector<bool> claimed(voxels->size(), false);
  for (auto& [s, k] : found) {
    bool duplicate = false;
    for (int i : s.voxel_indices) duplicate = duplicate || claimed[i];
    for (const auto& [other, other_plane] : solids) duplicate = duplicate || (other.p_BG - s.p_BG).norm() < p.merge_distance_m;
    if (duplicate) continue;
    for (int i : s.voxel_indices) claimed[i] = true;
    solids.emplace_back(std::move(s), k);
  }
  // One object in two clusters: a knob's ball and, behind it along the camera's rays, its neck
  // and rose (the ball hides what joins them), or one knob over two planes. Their footprints on
  // the door (the clusters projected onto the plane of the one standing farther off) overlap; that
  // one is the handle as the hand meets it, the other a grasp point 5–7 cm behind it (dev2: 4 of
  // 25 false-positive views, session 18; over two planes, dev3's ajar door, session 31:
  // clusters_behind_others in solid_overlap.cpp).
  if (p.solid_overlap_fraction > 0.0 && solids.size() > 1) {
    const std::vector<bool> behind = clusters_behind_others(solids, det.planes, p);
    std::vector<std::pair<SolidCluster, int>> front;
    for (std::size_t a = 0; a < solids.size(); ++a)
      if (!behind[a]) front.push_back(std::move(solids[a]));
    solids = std::move(front);
  }
  std::vector<cv::Rect> boxes;
  for (const auto& sp : solids) boxes.push_back(view ? pixel_box_of(*view, *sp.first.points_B) : cv::Rect());
  det.times.solid = clock.lap_ms();

  for (const auto& sp : solids) {
    const auto& [s, plane_index] = sp;
    Candidate c;
    c.kind = CandidateKind::kSolid;
    c.p_BG = s.p_BG;
    c.point_count = static_cast<int>(s.points_B->size());
    c.height_above_plane_m = s.top_m;
    c.extent_m = s.extent_m;
    c.plane = det.planes[plane_index];
    c.plane_index = plane_index;
    if (view) {
      c.pixel_box = boxes[static_cast<std::size_t>(&sp - solids.data())];
      if (!c.pixel_box.empty()) c.top_extent_m = top_layer_extent_m(*view, c.plane, c.p_BG, c.pixel_box, s.top_m, p.top_layer_m, p.voxel_m);
      const int m = p.border_margin_px;
      c.cut_by_image_border = !c.pixel_box.empty() && (c.pixel_box.x <= m || c.pixel_box.y <= m ||
                                                       c.pixel_box.br().x >= view->intrinsics.width - m ||
                                                       c.pixel_box.br().y >= view->intrinsics.height - m);
    }
    det.candidates.push_back(std::move(c));
  }

  cv::Mat plane_labels;
  // The regions without returns, shared by the specular stage and the reflective patches.
  const NoReturns regions = view && p.detect_specular ? no_returns(*view, p) : NoReturns{};
  if (view && p.detect_specular) {
    for (HoleCluster& h : find_specular_handles(*view, det.planes, p, plane_labels, &regions)) {
      // A hole next to a solid candidate is that handle's own shadow or dropout — unless the hole
      // is bigger than the solid part: then the solid part is the highlight of a specular handle,
      // and the hole describes the handle better. Bigger, but only touching the solid part's box
      // margin, with its centroid farther than merge_distance_m: another object beside it (a mail
      // slot under a knob), which keeps its own candidate and does not take the knob's place.
      bool near_solid = false;
      Candidate* replace = nullptr;
      for (Candidate& s : det.candidates) {
        if (s.kind != CandidateKind::kSolid) continue;
        const cv::Rect grown = s.pixel_box + cv::Size(2 * p.merge_margin_px, 2 * p.merge_margin_px) -
                               cv::Point(p.merge_margin_px, p.merge_margin_px);
        const bool close = (s.p_BG - h.p_BG_centroid).norm() < p.merge_distance_m;
        if (!close && (grown & h.box).empty()) continue;
        const bool bigger = static_cast<int>(h.pixels.size()) > s.pixel_box.area();
        if (bigger && !close && (s.pixel_box & h.box).empty()) continue;
        near_solid = true;
        if (bigger) replace = &s;
      }
      if (near_solid && replace == nullptr) continue;
      Candidate c;
      c.kind = CandidateKind::kSpecular;
      c.p_BG = h.p_BG;
      c.pixel_box = h.box;
      c.pixel_count = static_cast<int>(h.pixels.size());
      c.glint_px = h.glint_px;
      c.height_above_plane_m = p.grasp_offset_m;
      c.extent_m = h.extent_m;
      c.plane = det.planes[h.plane_index];
      c.plane_index = h.plane_index;
      if (replace != nullptr) {
        *replace = std::move(c);
      } else {
        det.candidates.push_back(std::move(c));
      }
    }
  } else {
    det.specular_skipped = true;
  }
  det.times.specular = clock.lap_ms();

  if (!det.candidates.empty()) {
    std::vector<std::optional<SideEstimator>> sides(det.planes.size());
    for (Candidate& c : det.candidates) {
      auto& estimator = sides[c.plane_index];
      if (!estimator) estimator.emplace(view ? &*view : nullptr, *voxels, inliers[c.plane_index], c.plane, p);
      const SideEstimate e = estimator->side_of(c.p_BG, 0.5 * c.extent_m.x());
      c.side = e.side;
      c.edge_distance_m = e.edge_distance_m;
    }
  }
  det.times.side = clock.lap_ms();

  // Images: from the unmodified cloud (all points, not only the height band).
  CloudB::Ptr all_B;
  if (!view && !det.candidates.empty()) {
    all_B = std::make_shared<CloudB>();
    for (const auto& q : cloud_C) {
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
      const Eigen::Vector3d b = X_BC * Eigen::Vector3d(q.x, q.y, q.z);
      all_B->push_back(PointB(static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z())));
    }
  }
  const cv::Mat patches = view && p.shadow_fill_width_m > 0 ? reflective_patches(*view, plane_labels, p, &regions) : cv::Mat();
  for (Candidate& c : det.candidates) {
    c.out_of_envelope = outside_operating_envelope(c.p_BG, p_BC, p);
    if (p.geometry_gate) {
      const std::string knob = implausible_handle_geometry(c, 1, p), lever = implausible_handle_geometry(c, 2, p);
      if (!knob.empty() && !lever.empty()) c.implausible = knob + "; " + lever;
    }
    // Neither is classified (it could never be accepted): no images, unless asked for.
    if ((!c.implausible.empty() || !c.out_of_envelope.empty()) && !p.images_for_unclassified) continue;
    CandidateImages img = candidate_images(view ? &*view : nullptr, all_B.get(), c.plane, c.p_BG,
                                           c.height_above_plane_m, p, &patches);
    c.shadow_image = img.shadow;
    c.height_image = img.height;
    c.hole_image = img.hole;
  }
  det.times.images = clock.lap_ms();
  det.times.total = clock.total_ms();
  return det;
}

}  // namespace doorsim::perception
