#pragma once
// An ensemble decision by hand, for tests of what is done with decisions (scoring, vetoes).
#include "doorsim/ensemble/stacked_ensemble.h"

namespace doorsim::testing {

inline ensemble::Decision decision(int type, bool accepted) {
  ensemble::Decision d;
  d.type = type;
  d.accepted = accepted;
  return d;
}

}  // namespace doorsim::testing
