#pragma once
// Matching detector candidates to a rendered frame's truth (a candidate is a handle when its
// grasp point lies within 5 cm of a truth handle's), and naming what each candidate hit.
#include <nlohmann/json.hpp>

#include "doorsim/perception/candidate.h"
#include "doorsim/sim/frame.h"

namespace doorsim::tools {

constexpr double kMatchRadiusM = 0.05;

/// {"candidates": [{index, handle (name or null), type, distance_m, hit}], "handles": [{name,
/// found, error_m, side_correct}]}. `hit` is the class the candidate's pixels mostly show
/// (a fixture's kind when any fixture is in its box, else wall/door/frame/floor/none).
nlohmann::json match_to_truth(const perception::Detection& detection, const sim::Frame& frame);

}  // namespace doorsim::tools
