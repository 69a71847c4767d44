#pragma once
// What a real robot does not know exactly, drawn per view: where the door is (the head is aimed
// from a noisy door prior, never from the handle) and where its camera is (the detector gets the
// nominal camera pose, the frame was rendered from the true one). Every draw is a pure function of
// the view's sensor seed, so a view is reproduced from its record alone.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "doorsim/core/yaml_node.h"
#include "doorsim/perception/door_opening.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenes/scene_truth.h"

namespace doorsim::scenarios {

/// The door prior's aim point in W: the door leaf's centre along its width (in the leaf's face)
/// at 1.0 m above the floor, moved by along ∈ U(±prior.along_m) along the leaf's face direction
/// (W y for a closed door) and height ∈ U(±prior.height_m); without a door, W (0, along, 1.0 +
/// height). Drawn from std::mt19937_64 seeded by hash_of(seed, 0xa1).
Eigen::Vector3d door_prior_point(const scenes::SceneTruth& truth, const HeadPrior& prior, std::uint64_t seed);

/// The door opening the map gives, in B for the base pose X_WB: the opening's true width, its
/// centre moved across the wall by the same `along` error as door_prior_point's (same seed), and
/// the wall's direction; the opening of the frame, not the leaf's place (an ajar leaf swings out
/// of it). nullopt without a door.
std::optional<perception::DoorOpening> door_opening_prior(const scenes::SceneTruth& truth, const HeadPrior& prior,
                                                          std::uint64_t seed, const Eigen::Isometry3d& X_WB);

/// A camera calibration error: rotation about C's x, y, z (deg) and translation in C (m).
struct CalibrationError {
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  double x_m = 0, y_m = 0, z_m = 0;
  /// X_err with R = Rz(yaw) Ry(pitch) Rx(roll): X_BC_nominal = X_BC_true · X_err. Identity for 0.
  Eigen::Isometry3d X_err() const;
  /// "roll pitch yaw x y z" (deg, m), shortest round-trip decimals: `doorsim detect --extrinsics-error`.
  std::string text() const;
  bool is_zero() const { return !roll_deg && !pitch_deg && !yaw_deg && !x_m && !y_m && !z_m; }
};

/// `extrinsics_error: {angle_deg, offset_m}` (each 0–0.5; a missing one keeps `fallback`'s), as
/// suites and dataset configs write it.
ExtrinsicsError read_extrinsics_error(const YamlNode& node, ExtrinsicsError fallback);

/// Each angle uniform in ±error.angle_deg, each offset uniform in ±error.offset_m, from
/// std::mt19937_64 seeded by hash_of(seed, 0xca1); all zero when both bounds are 0.
CalibrationError draw_calibration_error(const ExtrinsicsError& error, std::uint64_t seed);

}  // namespace doorsim::scenarios
