#pragma once
// Tukey's honestly-significant-difference test (Tukey–Kramer for unequal group sizes): every
// pairwise difference of group means against the studentized range of k groups, with the pooled
// within-group variance (df = N − k). Used on the per-fold F0.5 of the top configurations (thesis
// 8.3) and of the stacking ensembles (8.4, appendix B).
#include <vector>

namespace doorsim::ensemble {

struct TukeyResult {
  std::vector<double> means;
  double mse = 0;   ///< pooled within-group variance
  double df = 0;    ///< N − k
  /// p[i][j]: adjusted p-value of "group i and group j have the same mean" (1 on the diagonal).
  std::vector<std::vector<double>> p;
};

/// Each group needs at least one value and the whole at least k + 1 values.
TukeyResult tukey_hsd(const std::vector<std::vector<double>>& groups);

/// Indices of the groups not significantly different (p ≥ alpha) from the one with the highest
/// mean (which is included), in the order given.
std::vector<int> equivalent_to_best(const TukeyResult& result, double alpha = 0.05);

}  // namespace doorsim::ensemble
