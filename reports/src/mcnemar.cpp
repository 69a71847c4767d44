#include "doorsim/reports/mcnemar.h"

#include <algorithm>

#include "doorsim/core/rate_stats.h"

namespace doorsim::reports {

double mcnemar_exact_p(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  return std::min(1.0, 2.0 * core::binomial_cdf(std::min(b, c), n, 0.5));
}

}  // namespace doorsim::reports
