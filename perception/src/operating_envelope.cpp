#include "doorsim/perception/operating_envelope.h"

#include <cmath>
#include <fmt/format.h>

namespace doorsim::perception {

std::string outside_operating_envelope(const Eigen::Vector3d& p_BG, const Eigen::Vector3d& p_BC,
                                       const DetectorParams& p) {
  if (!p.operating_envelope) return {};
  const double range_m = (p_BG - p_BC).norm();
  if (range_m > p.max_range_m) {
    return fmt::format("{:.2f} m from the camera > max_range_m {:.2f} m", range_m, p.max_range_m);
  }
  // B's z is height above the floor; the pose's uncertainty moves it by up to this at that range.
  const double tolerance_m = p.pose_offset_uncertainty_m + range_m * std::tan(p.pose_angle_uncertainty_rad);
  const double height_m = p_BG.z();
  if (height_m + tolerance_m < p.envelope_min_height_m || height_m - tolerance_m > p.envelope_max_height_m) {
    return fmt::format("{:.2f} m high (±{:.3f} m for the camera pose) outside the handle band {:.2f}–{:.2f} m",
                       height_m, tolerance_m, p.envelope_min_height_m, p.envelope_max_height_m);
  }
  return {};
}

}  // namespace doorsim::perception
