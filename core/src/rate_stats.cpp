#include "doorsim/core/rate_stats.h"

#include <cmath>
#include <stdexcept>

namespace doorsim::core {
namespace {

// Continued fraction of the incomplete beta (modified Lentz), valid for x < (a + 1)/(a + b + 2).
double beta_fraction(double a, double b, double x) {
  const double tiny = 1e-300, eps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < eps) break;
  }
  return h;
}

// The p solving f(p) = target for f increasing in p on [0, 1], by bisection.
template <class F>
double solve_increasing(F&& f, double target) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0 && b > 0)) throw std::invalid_argument("incomplete beta: a and b must be positive");
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

double binomial_cdf(int k, int n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  // P(X ≤ k) = I_{1−p}(n − k, k + 1).
  return regularized_incomplete_beta(n - k, k + 1.0, 1.0 - p);
}

double clopper_pearson_upper(int k, int n, double confidence) {
  if (n <= 0 || k >= n) return 1.0;
  const double alpha = 1.0 - confidence;
  if (k == 0) return 1.0 - std::pow(alpha, 1.0 / n);
  // P(X ≤ k; p) decreases in p: solve 1 − P(X ≤ k; p) = 1 − alpha.
  return solve_increasing([&](double p) { return 1.0 - binomial_cdf(k, n, p); }, 1.0 - alpha);
}

double clopper_pearson_lower(int k, int n, double confidence) {
  if (n <= 0 || k <= 0) return 0.0;
  const double alpha = 1.0 - confidence;
  if (k == n) return std::pow(alpha, 1.0 / n);
  // P(X ≥ k; p) = 1 − P(X ≤ k − 1; p) increases in p.
  return solve_increasing([&](double p) { return 1.0 - binomial_cdf(k - 1, n, p); }, alpha);
}

int views_needed_for_zero(double limit, double confidence) {
  if (!(limit > 0 && limit < 1)) return limit >= 1 ? 1 : -1;
  const int n = static_cast<int>(std::ceil(std::log(1.0 - confidence) / std::log1p(-limit) - 1e-12));
  return std::max(1, n);
}

}  // namespace doorsim::core
