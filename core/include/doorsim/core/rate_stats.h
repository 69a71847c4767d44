#pragma once
// Rates with exact binomial confidence bounds (Clopper–Pearson), for the statistical gates: "0
// false positives in 40 views" bounds the per-view false-positive rate by 7.2% (95%, one-sided),
// which does not pass a 1% limit. Also the binomial test of the reject margins' `significant` kind
// rule (ensemble/src/reject_margins.cpp) and the exact McNemar test (reports/).
namespace doorsim::core {

/// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 ≤ x ≤ 1.
double regularized_incomplete_beta(double a, double b, double x);

/// P(X ≤ k) for X ~ Binomial(n, p).
double binomial_cdf(int k, int n, double p);

/// One-sided upper confidence bound on p from k successes in n trials: the p at which
/// P(X ≤ k) = 1 − confidence (1 when k = n; for n = 0, 1).
double clopper_pearson_upper(int k, int n, double confidence = 0.95);
/// One-sided lower bound: the p at which P(X ≥ k) = 1 − confidence (0 when k = 0).
double clopper_pearson_lower(int k, int n, double confidence = 0.95);

/// Views needed, all without a false positive, for the upper bound to be at most `limit`
/// (0 < limit < 1).
int views_needed_for_zero(double limit, double confidence = 0.95);

}  // namespace doorsim::core
