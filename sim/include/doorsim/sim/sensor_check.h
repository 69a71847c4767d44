#pragma once
// Calibration of the sensor model against the published figures: renders small calibration
// scenes (fronto-parallel walls, a box in front of a wall, a chrome and a matte lever head-on,
// walls at 30° and 85° incidence) through a profile and measures what comes out.
// `doorsim sensor-check` prints these rows; the sim tests assert on them.
#include <cstdint>
#include <string>
#include <vector>

#include "doorsim/sim/sensor_profile.h"

namespace doorsim::sim {

struct CheckRow {
  std::string check;      ///< what is measured, e.g. "sigma_z wall 2.0 m"
  std::string unit;       ///< "mm", "px", "%"
  double expected = 0.0;  ///< published / required value
  double measured = 0.0;
  std::string tolerance;  ///< how pass is decided, e.g. "±15%"
  bool pass = false;
};

/// Runs every calibration check with `profile` and `seed`. Checks that need an effect the profile
/// switches off are still run and simply report what comes out.
std::vector<CheckRow> run_sensor_check(const SensorProfile& profile, std::uint64_t seed);

}  // namespace doorsim::sim
