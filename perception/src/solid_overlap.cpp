// Stage 5, after the clusters of every plane: which solid clusters are another's hidden part.
#include <algorithm>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {
namespace {

// A cluster's box on a plane, in the plane's frame F (x, y in the plane).
Eigen::AlignedBox2d footprint_F(const SolidCluster& c, const Eigen::Isometry3d& X_FB) {
  Eigen::AlignedBox2d box;
  for (const auto& q : *c.points_B) box.extend((X_FB * q.getVector3fMap().cast<double>()).head<2>());
  return box;
}

}  // namespace

std::vector<bool> clusters_behind_others(const std::vector<std::pair<SolidCluster, int>>& solids,
                                         const std::vector<DoorPlane>& planes, const DetectorParams& p) {
  // Each cluster's footprint on, and farthest point off, each plane a cluster stands on, once
  // (where in the plane its frame starts shifts every box alike, so one frame per plane serves
  // every pair).
  std::vector<std::vector<Eigen::AlignedBox2d>> footprints(planes.size());
  std::vector<std::vector<double>> tops_m(planes.size());
  for (const auto& sp : solids) {
    const auto k = static_cast<std::size_t>(sp.second);
    if (!footprints[k].empty()) continue;
    const DoorPlane& plane = planes[k];
    const Eigen::Isometry3d X_FB = plane_frame(plane, sp.first.p_BG).inverse();
    for (const auto& other : solids) {
      footprints[k].push_back(footprint_F(other.first, X_FB));
      double top = 0.0;
      for (const auto& q : *other.first.points_B) top = std::max(top, plane.signed_distance(q.getVector3fMap().cast<double>()));
      tops_m[k].push_back(top);
    }
  }
  // The footprints share solid_overlap_fraction of the smaller, or (`of_b`) of b's own.
  const auto overlap = [&](std::size_t plane, std::size_t a, std::size_t b, bool of_b) {
    const Eigen::AlignedBox2d &fa = footprints[plane][a], &fb = footprints[plane][b];
    const Eigen::AlignedBox2d shared = fa.intersection(fb);  // empty: volume() is not 0
    const double reference = of_b ? fb.volume() : std::min(fa.volume(), fb.volume());
    return reference > 0.0 && !shared.isEmpty() && shared.volume() >= p.solid_overlap_fraction * reference;
  };
  std::vector<bool> behind(solids.size(), false);
  for (std::size_t a = 0; a < solids.size(); ++a) {
    const auto plane_a = static_cast<std::size_t>(solids[a].second);
    for (std::size_t b = 0; b < solids.size(); ++b) {
      if (a == b) continue;
      const SolidCluster &lower = solids[a].first, &upper = solids[b].first;
      const auto plane_b = static_cast<std::size_t>(solids[b].second);
      // On the plane of the one standing farther off its own plane (sessions 18–30).
      const bool a_stands_farther = lower.top_m > upper.top_m || (lower.top_m == upper.top_m && a < b);
      if (!a_stands_farther && overlap(plane_b, a, b, false)) behind[a] = true;
      // Over two planes (a knob's ball taken over a jamb beside an ajar door, its rose over the
      // door) the tops, each off its own plane, do not compare: on a's plane, from which a's
      // grasp point is measured, b stands farther off, but not beyond what a handle on that
      // plane reaches (prism_max_height_m), and b's footprint lies over a's. A frame's or a wall's
      // cluster over a wall nearer than the door stands farther off the door than a knob on it:
      // its footprint can hold the knob's (it is not over the knob but in front of the wall), or
      // it stands farther than any handle (dev's `gen_0300155`: 45 cm off, along the normal).
      if (p.solid_overlap_across_planes && plane_a != plane_b && tops_m[plane_a][b] > tops_m[plane_a][a] &&
          tops_m[plane_a][b] <= p.prism_max_height_m && overlap(plane_a, a, b, true)) {
        behind[a] = true;
      }
    }
  }
  return behind;
}

}  // namespace doorsim::perception
