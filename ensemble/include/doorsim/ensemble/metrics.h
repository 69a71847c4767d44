#pragma once
// Binary classification metrics, with the thesis's errata applied (DESIGN.md): precision is
// PPV = TP/(TP+FP); F0.5 = 1.25·PPV·TPR / (0.25·PPV + TPR).
#include <cstdint>

namespace doorsim::ensemble {

struct Confusion {
  std::int64_t tp = 0, fp = 0, tn = 0, fn = 0;
  void add(bool truth, bool predicted);
  std::int64_t total() const { return tp + fp + tn + fn; }
};

struct Metrics {
  double ppv = 0, tpr = 0, acc = 0, f1 = 0, f05 = 0;
  /// The classifier predicted one class only (never or always positive): F0.5 is set to 0, as
  /// in the thesis, and this flag says why.
  bool single_class = false;
};

/// Metrics of a confusion matrix; undefined ratios (0/0) are 0.
Metrics compute_metrics(const Confusion& c);

}  // namespace doorsim::ensemble
