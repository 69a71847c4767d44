#include "doorsim/scenarios/miss_cause.h"

namespace doorsim::scenarios {

int miss_cause_rank(const ensemble::Decision& d) {
  if (d.is_handle()) return 6;
  if (!d.out_of_envelope.empty()) return 1;
  if (d.door_context) return 5;
  if (!d.veto.empty()) return 4;
  return d.type != 0 ? 3 : 2;
}

const char* miss_cause_name(int rank) {
  static constexpr const char* kCauses[] = {"not detected", "out of envelope", "type 0", "below margin",
                                            "geometry",     "door context",    "wrong type"};
  return rank >= 0 && rank < 7 ? kCauses[rank] : "not detected";
}

}  // namespace doorsim::scenarios
