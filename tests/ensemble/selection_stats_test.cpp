#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "doorsim/ensemble/selection.h"
#include "doorsim/ensemble/studentized_range.h"
#include "doorsim/ensemble/tukey_hsd.h"

namespace doorsim::ensemble {
namespace {

TEST(StudentizedRange, MatchesPublishedValues) {
  // The reference values, then values from the standard tables (Harter 1960; Lund & Lund 1983).
  EXPECT_NEAR(studentized_range_cdf(3.5, 2, 10), 0.96717, 5e-5);
  EXPECT_NEAR(studentized_range_quantile(0.95, 3, 30), 3.4864, 5e-4);
  EXPECT_NEAR(studentized_range_quantile(0.95, 10, 90), 4.5883, 5e-4);
  EXPECT_NEAR(studentized_range_quantile(0.95, 2, 5), 3.635, 2e-3);
  EXPECT_NEAR(studentized_range_quantile(0.95, 3, 2), 8.331, 2e-3);
  EXPECT_NEAR(studentized_range_quantile(0.95, 20, 10), 6.47, 5e-3);
  EXPECT_NEAR(studentized_range_quantile(0.99, 10, 60), 5.45, 5e-3);
  EXPECT_NEAR(studentized_range_quantile(0.95, 2, 1e9), 2.772, 1e-3);  // sqrt(2)·1.95996
  EXPECT_NEAR(studentized_range_quantile(0.95, 5, 1e9), 3.858, 1e-3);
  // k = 2 is |z1 − z2| / s: with df = ∞, P(Q < q) = 2Φ(q/√2) − 1.
  for (double q : {0.5, 1.0, 2.0, 3.0}) {
    EXPECT_NEAR(studentized_range_cdf(q, 2, 1e9), std::erf(q / 2.0), 1e-6) << q;
  }
}

TEST(StudentizedRange, CdfIsMonotoneAndInvertsItsQuantile) {
  for (int k : {2, 10, 44}) {
    for (double df : {3.0, 90.0, 396.0}) {
      double last = 0;
      for (double q = 0.5; q < 9; q += 0.5) {
        const double p = studentized_range_cdf(q, k, df);
        EXPECT_GE(p, last - 1e-9) << k << " " << df << " " << q;
        last = p;
      }
      for (double p : {0.5, 0.95}) {
        EXPECT_NEAR(studentized_range_cdf(studentized_range_quantile(p, k, df), k, df), p, 1e-6);
      }
    }
  }
  EXPECT_EQ(studentized_range_cdf(0.0, 3, 10), 0.0);
}

TEST(TukeyHsd, KnownAnswer) {
  // Means 2, 3, 8; each group's sum of squares 2, so MSE = 6 / 6 = 1 and SE = sqrt(1/3).
  const TukeyResult r = tukey_hsd({{1, 2, 3}, {2, 3, 4}, {7, 8, 9}});
  EXPECT_DOUBLE_EQ(r.mse, 1.0);
  EXPECT_DOUBLE_EQ(r.df, 6.0);
  EXPECT_NEAR(r.p[0][1], 1.0 - studentized_range_cdf(std::sqrt(3.0), 3, 6), 1e-12);
  EXPECT_GT(r.p[0][1], 0.4);   // a difference of one standard error: nowhere near significant
  EXPECT_LT(r.p[0][2], 0.001);  // six: certain
  EXPECT_LT(r.p[1][2], 0.01);  // five
  EXPECT_EQ(r.p[2][0], r.p[0][2]);
  // The best is the third group; the other two are significantly worse.
  EXPECT_EQ(not_significantly_worse(r), std::vector<int>({2}));
  // Two groups with no variance: equal means are equivalent, different means are not.
  const TukeyResult flat = tukey_hsd({{1, 1}, {1, 1}, {0.5, 0.5}});
  EXPECT_EQ(flat.p[0][1], 1.0);
  EXPECT_EQ(flat.p[0][2], 0.0);
}

TEST(TukeyHsdBlocked, MatchesAPublishedRandomizedCompleteBlockDesign) {
  // Montgomery, Design and Analysis of Experiments, example 4.1 (vascular grafts): four extrusion
  // pressures (treatments) × six batches of resin (blocks). Its ANOVA table (table 4.4):
  //   treatments SS 178.17, df 3;  blocks SS 192.25, df 5;  error SS 109.89, df 15, MS 7.33;
  //   total SS 480.31, df 23.
  const std::vector<std::vector<double>> y = {{90.3, 89.2, 98.2, 93.9, 87.4, 97.9},
                                              {92.5, 89.5, 90.6, 94.7, 87.0, 95.8},
                                              {85.5, 90.8, 89.6, 86.2, 88.0, 93.4},
                                              {82.5, 89.5, 85.6, 87.4, 78.9, 90.7}};
  const TukeyResult r = tukey_hsd_blocked(y);
  EXPECT_TRUE(r.blocked);
  EXPECT_DOUBLE_EQ(r.df, 15.0);  // (g − 1)(k − 1) = 3 · 5
  EXPECT_NEAR(r.mse * r.df, 109.89, 0.005);
  EXPECT_NEAR(r.mse, 7.33, 0.005);
  EXPECT_NEAR(r.means[0], 92.82, 0.005);
  EXPECT_NEAR(r.means[3], 85.77, 0.005);
  // q(0.95; 4, 15) = 4.08 in the tables; every difference studentized by sqrt(MSE / 6) = 1.105,
  // so Tukey's HSD is 4.08 · 1.105 = 4.51 psi-units of strength.
  EXPECT_NEAR(r.q_critical, 4.08, 0.005);
  EXPECT_NEAR(r.se[0][3], std::sqrt(109.88625 / 15 / 6), 1e-9);
  // By hand: 9100 psi is 7.05 below 8500 (q = 6.38: p ≈ 0.002); 8900 is 3.90 below (q = 3.53,
  // under 4.08) and 8700 1.13 below: not significantly worse.
  EXPECT_NEAR(r.p[0][3], 1.0 - studentized_range_cdf(7.05 / 1.10496, 4, 15), 1e-3);
  EXPECT_LT(r.p[0][3], 0.01);
  EXPECT_GT(r.p[0][2], 0.05);
  EXPECT_GT(r.p[0][1], 0.5);
  EXPECT_EQ(not_significantly_worse(r), std::vector<int>({0, 1, 2}));
  // The simultaneous 95% interval of 9100 − 8500: −7.05 ± 4.51, all below zero; 8900 − 8500
  // reaches zero.
  EXPECT_NEAR(r.lower(3, 0), -7.05 - 4.08 * 1.10496, 0.02);
  EXPECT_NEAR(r.upper(3, 0), -7.05 + 4.08 * 1.10496, 0.02);
  EXPECT_LT(r.upper(3, 0), 0.0);
  EXPECT_GT(r.upper(2, 0), 0.0);
  // The one-way form on the same numbers counts the batches' differences as noise: its MSE is
  // the within-treatment variance (302.14 / 20 = 15.11 by hand), twice the blocked one, and every
  // p-value is larger.
  const TukeyResult one_way = tukey_hsd(y);
  EXPECT_NEAR(one_way.mse, 15.107, 0.001);
  EXPECT_DOUBLE_EQ(one_way.df, 20.0);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) EXPECT_LT(r.p[i][j], one_way.p[i][j]) << i << " " << j;
}

TEST(TukeyHsdBlocked, TwoByThreeByHand) {
  // Configurations a = (0.9, 0.8, 0.7), b = (0.8, 0.6, 0.7) on three folds. Means 0.8, 0.7; fold
  // means 0.85, 0.7, 0.7; grand 0.75. Residuals yᵢⱼ − ȳᵢ. − ȳ.ⱼ + ȳ..: a: 0, 0.05, −0.05; b: 0,
  // −0.05, 0.05. SS = 4 · 0.0025 = 0.01, df = 1 · 2, MSE = 0.005, se = sqrt(0.005 / 3).
  const TukeyResult r = tukey_hsd_blocked({{0.9, 0.8, 0.7}, {0.8, 0.6, 0.7}});
  EXPECT_NEAR(r.mse, 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(r.df, 2.0);
  EXPECT_NEAR(r.se[0][1], std::sqrt(0.005 / 3), 1e-12);
  // With two groups the studentized range is √2·|t|: q = 0.1 / 0.040825 = 2.449, t = 1.732 on 2
  // df, two-sided p = 0.2254 (t distribution: p = 1 − t / sqrt(t² + 2) for 2 df).
  const double t = 0.1 / std::sqrt(0.005 / 3) / std::sqrt(2.0);
  EXPECT_NEAR(r.p[0][1], 1.0 - t / std::sqrt(t * t + 2.0), 1e-5);
  EXPECT_NEAR(r.p[0][1], 0.2254, 1e-4);
  EXPECT_THROW(tukey_hsd_blocked({{0.9, 0.8}, {0.8}}), std::invalid_argument);  // not the same folds
}

TEST(TukeyHsdBlocked, AConsistentSmallGainOverHardAndEasyFoldsIsSignificant) {
  // Fold difficulty varies a lot (σ 0.05) and is shared; configuration a beats b on every fold
  // by 0.01 ± 0.002. Paired, that is certain; unpaired, the fold spread hides it.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01;
  std::vector<double> a, b;
  for (int f = 0; f < 10; ++f) {
    const double fold = 0.9 + 0.05 * n01(rng);
    b.push_back(fold);
    a.push_back(fold + 0.01 + 0.002 * n01(rng));
  }
  const TukeyResult paired = tukey_hsd_blocked({a, b}), unpaired = tukey_hsd({a, b});
  EXPECT_LT(paired.p[0][1], 0.001);
  EXPECT_GT(unpaired.p[0][1], 0.3);
  EXPECT_EQ(not_significantly_worse(paired), std::vector<int>({0}));
  EXPECT_EQ(not_significantly_worse(unpaired), std::vector<int>({0, 1}));
}

TEST(TukeyHsd, SimulatedEqualMeansAreRarelyFlagged) {
  // Under the null hypothesis the family-wise error rate of Tukey's test is at most alpha, in
  // both forms (the blocked one on data with a fold effect added, which it removes).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  int flagged = 0, flagged_blocked = 0;
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::vector<double>> g(5, std::vector<double>(10));
    for (auto& v : g)
      for (auto& x : v) x = 0.9 + 0.02 * n01(rng);
    const TukeyResult r = tukey_hsd(g);
    for (int f = 0; f < 10; ++f) {
      const double fold = 0.1 * n01(rng);
      for (auto& v : g) v[f] += fold;
    }
    const TukeyResult rb = tukey_hsd_blocked(g);
    bool any = false, any_blocked = false;
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) any = any || r.p[i][j] < 0.05, any_blocked = any_blocked || rb.p[i][j] < 0.05;
    flagged += any;
    flagged_blocked += any_blocked;
  }
  EXPECT_LE(flagged, trials * 0.05 + 3 * std::sqrt(trials * 0.05));  // 5% ± 3σ
  EXPECT_GE(flagged, 1);
  EXPECT_LE(flagged_blocked, trials * 0.05 + 3 * std::sqrt(trials * 0.05));
  EXPECT_GE(flagged_blocked, 1);
}

ConfigResult config(int type, const char* clf, double pca, std::vector<double> folds, std::size_t bytes,
                    std::vector<std::string> wrong) {
  ConfigResult c;
  c.type = type;
  c.feature = FeatureKind::kHog;
  c.retained_variance = pca;
  c.classifier = *classifier_from_name(clf);
  c.fold_f05 = folds;
  double s = 0;
  for (double v : folds) s += v;
  c.mean_f05 = s / folds.size();
  c.model_bytes = bytes;
  c.reduction_bytes = 1000;
  c.dims = 10;
  c.misclassified = std::move(wrong);
  return c;
}

TEST(Selection, SmallestEquivalentFootprintAndComplementarySets) {
  const std::vector<double> good = {0.95, 0.96, 0.94, 0.95, 0.97, 0.93, 0.95, 0.96, 0.94, 0.95};
  std::vector<double> bad = good;
  for (auto& v : bad) v -= 0.3;
  std::vector<ConfigResult> grid = {
      config(1, "SVM-RBF", 0.75, good, 50000, {"a", "b", "c"}),
      config(1, "KNN-3", 0.75, good, 900, {"a", "b", "c", "d"}),     // equivalent and smaller: chosen
      config(1, "RT-7", 0.75, bad, 10, {"e", "f"}),                  // smallest but significantly worse
      config(1, "ADA-REAL-2", 0.85, good, 800, {"b", "c", "d", "x"}),  // equivalent, smaller, but its own PCA
      config(1, "RT-19", 0.99, good, 5000, {"x", "y"}),              // covers a, b, c, d: the best complement
  };
  grid[3].reduction_bytes = 5000;
  SelectionOptions o;
  o.max_set = 3;
  const auto sel = select_classifiers(grid, o);
  ASSERT_EQ(sel.size(), 1u);
  const TypeSelection& s = sel[0];
  EXPECT_EQ(s.top[s.chosen].id(), "HOG-75-KNN-3");
  EXPECT_EQ(std::count(s.not_worse.begin(), s.not_worse.end(), 4), 0);  // RT-7 is last in `top`
  ASSERT_EQ(s.sets.size(), 3u);
  EXPECT_EQ(s.sets[0].size(), 1u);
  EXPECT_EQ(s.sets[1][1].id(), "HOG-99-RT-19");  // right on all four of KNN-3's errors
  EXPECT_EQ(s.uncovered[0], 4);
  EXPECT_EQ(s.uncovered[1], 0);
  EXPECT_FALSE(selection_markdown(sel).empty());
}

}  // namespace
}  // namespace doorsim::ensemble
