// Exact binomial bounds (Clopper–Pearson) and the binomial CDF, against published values and
// their defining property.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "doorsim/core/rate_stats.h"

namespace doorsim::core {
namespace {

TEST(ClopperPearson, ReferenceValues) {
  // 0 of n: 1 − 0.05^(1/n) exactly; 0 in 40 views does not pass a 1% limit.
  EXPECT_NEAR(clopper_pearson_upper(0, 40), 0.0722, 1e-4);
  EXPECT_GT(clopper_pearson_upper(0, 40), 0.01);
  EXPECT_EQ(views_needed_for_zero(0.01), 299);
  EXPECT_LE(clopper_pearson_upper(0, 299), 0.01);
  EXPECT_GT(clopper_pearson_upper(0, 298), 0.01);
  EXPECT_NEAR(clopper_pearson_upper(0, 3870), 7.74e-4, 1e-6);
  // Published one-sided 95% bounds (e.g. Clopper & Pearson 1934 tables; R binom.test).
  EXPECT_NEAR(clopper_pearson_upper(1, 100), 0.0466, 1e-4);
  EXPECT_NEAR(clopper_pearson_lower(45, 50), 0.8011, 1e-3);
  // The defining property, against a directly summed binomial CDF.
  for (int k : {1, 3, 10}) {
    const int n = 60;
    const double p = clopper_pearson_upper(k, n);
    double cdf = 0, term = std::pow(1 - p, n);
    for (int i = 0; i <= k; ++i) {
      cdf += term;
      term *= (n - i) / (i + 1.0) * p / (1 - p);
    }
    EXPECT_NEAR(cdf, 0.05, 1e-9) << k;
  }
  EXPECT_EQ(clopper_pearson_upper(7, 7), 1.0);
  EXPECT_EQ(clopper_pearson_lower(0, 7), 0.0);
}

TEST(BinomialCdf, AgainstADirectSum) {
  // The margins' significance test (ensemble/src/reject_margins.cpp) asks for P(X <= k) at
  // p = 0.995 with n in the hundreds: 72 of 78 right is far too few, 388 of 391 is not.
  for (const auto& [k, n, p] : {std::tuple{72, 78, 0.995}, {388, 391, 0.995}, {3, 10, 0.4}, {0, 5, 0.2}}) {
    double sum = 0;
    for (int i = 0; i <= k; ++i) {
      sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
                      (n - i) * std::log1p(-p));
    }
    EXPECT_NEAR(binomial_cdf(k, n, p), sum, 1e-12 + 1e-9 * sum) << k << " of " << n;
  }
  EXPECT_LT(binomial_cdf(72, 78, 0.995), 1e-5);
  EXPECT_GT(binomial_cdf(388, 391, 0.995), 0.05);
  EXPECT_EQ(binomial_cdf(5, 5, 0.3), 1.0);
}

}  // namespace
}  // namespace doorsim::core
