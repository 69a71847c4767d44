#pragma once
// The detector's operating envelope: where a handle the robot is asked to open can be. A
// candidate farther from the camera than max_range_m, or whose height above the floor cannot be
// in the handle band [envelope_min_height_m, envelope_max_height_m] even when moved by the camera
// pose's uncertainty (offset + range · tan(angle), the height error a pose error gives at that
// range), is "out of envelope": reported, never accepted. DetectorParams documents the defaults.
#include <Eigen/Core>
#include <string>

#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"

namespace doorsim::perception {

/// Empty when the grasp point p_BG (in B, m) is inside the envelope seen from the camera at p_BC
/// (in B, m), or when params.operating_envelope is false; otherwise the reason.
std::string outside_operating_envelope(const Eigen::Vector3d& p_BG, const Eigen::Vector3d& p_BC,
                                       const DetectorParams& params);

}  // namespace doorsim::perception
