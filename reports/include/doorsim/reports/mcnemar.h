#pragma once
// McNemar's exact test for paired binary outcomes (the same views, or the same handles, in two
// runs): only the discordant pairs count. b = pairs where only BASE had the outcome, c = pairs
// where only NEW had it; under "no change" each discordant pair goes either way with probability
// 1/2, so the two-sided p-value is min(1, 2 · P(X ≤ min(b, c))) for X ~ Binomial(b + c, 1/2).
namespace doorsim::reports {

struct McNemar {
  int b = 0;       ///< discordant pairs with the outcome in BASE only
  int c = 0;       ///< discordant pairs with the outcome in NEW only
  double p = 1.0;  ///< two-sided exact p-value (1 when b + c = 0)
};

/// Two-sided exact p-value of McNemar's test on b and c discordant pairs (b, c >= 0).
double mcnemar_exact_p(int b, int c);

inline McNemar mcnemar(int b, int c) { return {b, c, mcnemar_exact_p(b, c)}; }

}  // namespace doorsim::reports
