#pragma once
// Matching detector candidates to a rendered frame's truth: a candidate is a handle when its
// grasp point lies within 5 cm of a truth handle's grasp point (of the span between a pull bar's
// posts: anywhere along it is a grasp); what a candidate "hit" is the class its pixels
// mostly show (a fixture's kind when any fixture is in its box, else wall/door/frame/floor/none).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "doorsim/perception/candidate.h"
#include "doorsim/sim/frame.h"

namespace doorsim::scenarios {

constexpr double kMatchRadiusM = 0.05;

struct CandidateMatch {
  int handle = -1;          ///< index into truth handles, -1 when none is within kMatchRadiusM
  int type = 0;             ///< that handle's thesis type, 0 when none
  double nearest_m = -1.0;  ///< distance to the nearest handle, -1 when the scene has none
  std::string hit;          ///< semantic class its pixels mostly show
};

struct HandleMatch {
  int candidate = -1;  ///< the nearest candidate within kMatchRadiusM, -1 when missed
  double error_m = 0.0;
  bool side_correct = false;
};

struct TruthMatch {
  std::vector<CandidateMatch> candidates;
  std::vector<HandleMatch> handles;
};

TruthMatch match_to_truth(const perception::Detection& detection, const sim::Frame& frame);

/// {"candidates": [{index, handle, type, distance_m, hit}], "handles": [{name, found, candidate,
/// error_m, side, side_correct}]}
nlohmann::json to_json(const TruthMatch& match, const perception::Detection& detection, const sim::Frame& frame);

}  // namespace doorsim::scenarios
