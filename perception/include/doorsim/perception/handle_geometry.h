#pragma once
// Whether a candidate has the measured size of a handle of a given type (DetectorParams'
// "handle geometry" limits). The classifier judges the shadow image; this judges the cloud's
// extents, so an answer of Type 1 or 2 needs both.
#include <string>

#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"

namespace doorsim::perception {

/// Empty when `candidate` could be a handle of `type` (1 knob, 2 lever or bar; Type 0 and a
/// disabled gate always pass); otherwise the reason, e.g. "knob: 1.0 cm across < 3.0 cm".
std::string implausible_handle_geometry(const Candidate& candidate, int type, const DetectorParams& params);

}  // namespace doorsim::perception
