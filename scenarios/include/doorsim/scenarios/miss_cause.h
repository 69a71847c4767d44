#pragma once
// Why a handle was not found, from the decision on a candidate on it. When several candidates sit
// on one handle, the cause nearest to a find wins: the highest rank.
#include "doorsim/ensemble/stacked_ensemble.h"

namespace doorsim::scenarios {

/// 0 "not detected" (no candidate), 1 "out of envelope", 2 "type 0", 3 "below margin",
/// 4 "geometry" (the handle-geometry check), 5 "door context" (the door-context checks: no door edge near, or another handle on the door nearer its edge),
/// 6 "wrong type" (accepted, as the other handle type).
int miss_cause_rank(const ensemble::Decision& d);
const char* miss_cause_name(int rank);

}  // namespace doorsim::scenarios
