#include "doorsim/perception/door_opening.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

namespace doorsim::perception {

double beyond_opening_m(const DoorOpening& opening, const Eigen::Vector3d& p_B) {
  Eigen::Vector3d across = opening.along_B;
  across.z() = 0.0;  // across the wall: heights do not count
  const double n = across.norm();
  if (!(n > 0.0)) return 0.0;
  return std::abs(across.dot(p_B - opening.p_BO)) / n - opening.width_m / 2.0;
}

DoorOpening door_opening_from(double x_m, double y_m, double width_m, double across_yaw_deg) {
  const double yaw = across_yaw_deg * M_PI / 180.0;
  DoorOpening o;
  o.p_BO = Eigen::Vector3d(x_m, y_m, 0.0);
  o.along_B = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  o.width_m = width_m;
  return o;
}

namespace {
double across_yaw_deg(const DoorOpening& o) { return std::atan2(o.along_B.y(), o.along_B.x()) * 180.0 / M_PI; }
}  // namespace

std::string door_opening_text(const DoorOpening& opening) {
  return fmt::format("{} {} {} {}", opening.p_BO.x(), opening.p_BO.y(), opening.width_m, across_yaw_deg(opening));
}

DoorOpening via_text(const DoorOpening& opening) {
  return door_opening_from(opening.p_BO.x(), opening.p_BO.y(), opening.width_m, across_yaw_deg(opening));
}

}  // namespace doorsim::perception
