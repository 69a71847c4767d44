#include "doorsim/ensemble/metrics.h"

namespace doorsim::ensemble {

void Confusion::add(bool truth, bool predicted) {
  if (truth && predicted) ++tp;
  else if (!truth && predicted) ++fp;
  else if (!truth && !predicted) ++tn;
  else ++fn;
}

Metrics compute_metrics(const Confusion& c) {
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  Metrics m;
  m.ppv = ratio(c.tp, c.tp + c.fp);
  m.tpr = ratio(c.tp, c.tp + c.fn);
  m.acc = ratio(c.tp + c.tn, c.total());
  m.f1 = ratio(2.0 * m.ppv * m.tpr, m.ppv + m.tpr);
  m.f05 = ratio(1.25 * m.ppv * m.tpr, 0.25 * m.ppv + m.tpr);
  const bool never_positive = c.tp + c.fp == 0;
  const bool always_positive = c.tn + c.fn == 0;
  if (c.total() > 0 && (never_positive || always_positive)) {
    m.single_class = true;
    m.f05 = 0.0;
  }
  return m;
}

}  // namespace doorsim::ensemble
