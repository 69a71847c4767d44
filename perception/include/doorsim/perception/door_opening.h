#pragma once
// The door opening as the robot's map gives it (beyond the thesis): where the opening is across
// the wall and how wide it is, in the robot's base frame B, with the map's and localization's
// error. A handle sits on the leaf, inside the opening (knobs and levers 5.5–7.5 cm from the latch
// edge, pull bars 10–30 cm); a towel bar, a handrail or a thermostat beside the casing lies
// outside it. The door-opening check (DetectorParams::door_opening_gate) refuses handle answers
// whose grasp point lies more than door_opening_tolerance_m beyond either side of the opening.
#include <Eigen/Core>
#include <string>

namespace doorsim::perception {

struct DoorOpening {
  Eigen::Vector3d p_BO = Eigen::Vector3d::Zero();      ///< the opening's centre, in B, m (any height)
  Eigen::Vector3d along_B = Eigen::Vector3d::UnitY();  ///< unit, horizontal, across the opening (either way)
  double width_m = 0.0;                                ///< the opening's width, m
};

/// How far p_B lies beyond the nearer side of the opening, measured across the wall (horizontal,
/// along `along_B`), m; negative inside the opening.
double beyond_opening_m(const DoorOpening& opening, const Eigen::Vector3d& p_B);

/// An opening from a command line's four numbers: its centre's x and y in B (m), its width (m),
/// and the yaw in B of the direction across it (degrees; 90 for a door straight ahead).
DoorOpening door_opening_from(double x_m, double y_m, double width_m, double across_yaw_deg);

/// The same four numbers, "x_m y_m width_m across_yaw_deg", shortest round-trip decimals: what
/// `doorsim detect --door-opening` takes. door_opening_from of them gives the opening `run` checks.
std::string door_opening_text(const DoorOpening& opening);

/// door_opening_from of the four numbers door_opening_text prints (shortest round-trip decimals
/// read back give the same doubles): the opening a reproduce command's --door-opening gives.
DoorOpening via_text(const DoorOpening& opening);

}  // namespace doorsim::perception
