#include "doorsim/scenarios/view_perturbation.h"

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "doorsim/core/hash.h"

namespace doorsim::scenarios {
namespace {

// A uniform draw in ±half; no draw is consumed differently when half is 0, so turning one error
// off leaves the others' values unchanged.
double uniform(std::mt19937_64& rng, double half) {
  const double u = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  return half == 0 ? 0.0 : half * u;  // never -0: the reproduce command prints these
}

// The prior's errors along the door's face and in height, drawn from the view's seed.
struct PriorError {
  double along = 0, height = 0;
};
PriorError draw_prior_error(const HeadPrior& prior, std::uint64_t seed) {
  std::mt19937_64 rng(hash_of(seed, 0xa1));
  PriorError e;
  e.along = uniform(rng, prior.along_m);
  e.height = uniform(rng, prior.height_m);
  return e;
}

}  // namespace

Eigen::Vector3d door_prior_point(const scenes::SceneTruth& truth, const HeadPrior& prior, std::uint64_t seed) {
  constexpr double kPriorHeightM = 1.0;  // the map knows the door, not its handle: aim at handle height
  const auto [along, height] = draw_prior_error(prior, seed);
  if (!truth.door.present) return {0.0, along, kPriorHeightM + height};
  // D: origin at the hinge edge on the leaf's face, y along the leaf towards the latch for a left
  // hinge (aim_point in sim/ uses the same centre).
  const double s = truth.door.hinge_side == scenes::HingeSide::kLeft ? 1.0 : -1.0;
  return truth.door.X_WD * Eigen::Vector3d(0.0, s * truth.door.width_m / 2 + along, kPriorHeightM + height);
}

std::optional<perception::DoorOpening> door_opening_prior(const scenes::SceneTruth& truth, const HeadPrior& prior,
                                                          std::uint64_t seed, const Eigen::Isometry3d& X_WB) {
  if (!truth.door.present) return std::nullopt;
  const double s = truth.door.hinge_side == scenes::HingeSide::kLeft ? 1.0 : -1.0;
  // The frame's opening: D with the leaf's swing (s · ajar_rad about z at the hinge) undone.
  Eigen::Isometry3d X_WO = truth.door.X_WD;
  X_WO.rotate(Eigen::AngleAxisd(-s * truth.door.ajar_rad, Eigen::Vector3d::UnitZ()));
  const double along = draw_prior_error(prior, seed).along;
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  perception::DoorOpening o;
  o.p_BO = X_BW * (X_WO * Eigen::Vector3d(0.0, s * truth.door.width_m / 2 + along, 0.0));
  o.along_B = X_BW.linear() * (X_WO.linear() * Eigen::Vector3d::UnitY());
  o.width_m = truth.door.width_m;
  return o;
}

Eigen::Isometry3d CalibrationError::X_err() const {
  const double d = M_PI / 180.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw_deg * d, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * d, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * d, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  return X;
}

std::string CalibrationError::text() const {
  return fmt::format("{} {} {} {} {} {}", roll_deg, pitch_deg, yaw_deg, x_m, y_m, z_m);
}

CalibrationError draw_calibration_error(const ExtrinsicsError& error, std::uint64_t seed) {
  std::mt19937_64 rng(hash_of(seed, 0xca1));
  CalibrationError e;
  e.roll_deg = uniform(rng, error.angle_deg);
  e.pitch_deg = uniform(rng, error.angle_deg);
  e.yaw_deg = uniform(rng, error.angle_deg);
  e.x_m = uniform(rng, error.offset_m);
  e.y_m = uniform(rng, error.offset_m);
  e.z_m = uniform(rng, error.offset_m);
  return e;
}

ExtrinsicsError read_extrinsics_error(const YamlNode& e, ExtrinsicsError fallback) {
  if (!e.is_map()) e.fail("expected {angle_deg: DEG, offset_m: M}");
  e.allow_only({"angle_deg", "offset_m"});
  fallback.angle_deg = e.number_or("angle_deg", fallback.angle_deg, 0, 0.5);
  fallback.offset_m = e.number_or("offset_m", fallback.offset_m, 0, 0.5);
  return fallback;
}

}  // namespace doorsim::scenarios
