#pragma once
// Tukey's honestly-significant-difference test over the per-fold scores of several
// configurations (thesis 8.3, 8.4, appendix B).
//
// The folds are the same for every configuration: a randomized complete block design, g
// treatments (configurations) × k blocks (folds). A hard fold is hard for every configuration,
// so the fold effect is removed before the residual mean square is taken (two-way ANOVA without
// interaction): MSE = Σᵢⱼ (yᵢⱼ − ȳᵢ. − ȳ.ⱼ + ȳ..)² / ((g − 1)(k − 1)); each difference of means
// is studentized by sqrt(MSE / k) against the range of g means with (g − 1)(k − 1) degrees of
// freedom (tukey_hsd_blocked). The one-way Tukey–Kramer form (pooled within-group variance,
// df = N − g; tukey_hsd) treats the folds as independent samples: their shared difficulty then
// counts as noise, and it finds "no difference" where the paired one finds one.
#include <vector>

namespace doorsim::ensemble {

struct TukeyResult {
  std::vector<double> means;
  double mse = 0;   ///< residual mean square: within-group (one-way) or after the fold effect (blocked)
  double df = 0;    ///< N − g (one-way) or (g − 1)(k − 1) (blocked)
  bool blocked = false;
  double alpha = 0.05;
  double q_critical = 0;  ///< the studentized range's 1 − alpha quantile for g means and df
  /// p[i][j]: adjusted p-value of "group i and group j have the same mean" (1 on the diagonal).
  std::vector<std::vector<double>> p;
  /// se[i][j]: the standard error a difference is studentized by (q = |ȳᵢ − ȳⱼ| / se):
  /// sqrt(MSE / k) blocked, sqrt(MSE/2 · (1/nᵢ + 1/nⱼ)) one-way.
  std::vector<std::vector<double>> se;
  /// Tukey's simultaneous 1 − alpha interval of ȳᵢ − ȳⱼ: the difference ± q_critical · se[i][j].
  double lower(int i, int j) const;
  double upper(int i, int j) const;
};

/// One-way (Tukey–Kramer): each group needs at least one value and the whole at least g + 1.
TukeyResult tukey_hsd(const std::vector<std::vector<double>>& groups, double alpha = 0.05);

/// Blocked (paired folds): rows[i][j] is configuration i on fold j; every row the same length
/// k ≥ 2 (std::invalid_argument otherwise), g ≥ 2.
TukeyResult tukey_hsd_blocked(const std::vector<std::vector<double>>& rows, double alpha = 0.05);

/// The group with the highest mean (the first of equal ones).
int best_group(const TukeyResult& result);

/// Indices of the groups not significantly worse than the one with the highest mean (p ≥ alpha:
/// their simultaneous interval of the difference to the best reaches 0), the best included, in
/// the order given. Not "equivalent": a difference the folds cannot resolve may still be there.
std::vector<int> not_significantly_worse(const TukeyResult& result);

}  // namespace doorsim::ensemble
