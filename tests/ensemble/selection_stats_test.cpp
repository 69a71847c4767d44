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
  EXPECT_EQ(equivalent_to_best(r), std::vector<int>({2}));
  // Two groups with no variance: equal means are equivalent, different means are not.
  const TukeyResult flat = tukey_hsd({{1, 1}, {1, 1}, {0.5, 0.5}});
  EXPECT_EQ(flat.p[0][1], 1.0);
  EXPECT_EQ(flat.p[0][2], 0.0);
}

TEST(TukeyHsd, SimulatedEqualMeansAreRarelyFlagged) {
  // Under the null hypothesis the family-wise error rate of Tukey's test is at most alpha.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  int flagged = 0;
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::vector<double>> g(5, std::vector<double>(10));
    for (auto& v : g)
      for (auto& x : v) x = 0.9 + 0.02 * n01(rng);
    const TukeyResult r = tukey_hsd(g);
    bool any = false;
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) any = any || r.p[i][j] < 0.05;
    flagged += any;
  }
  EXPECT_LE(flagged, trials * 0.05 + 3 * std::sqrt(trials * 0.05));  // 5% ± 3σ
  EXPECT_GE(flagged, 1);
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
  EXPECT_EQ(std::count(s.equivalent.begin(), s.equivalent.end(), 4), 0);  // RT-7 is last in `top`
  ASSERT_EQ(s.sets.size(), 3u);
  EXPECT_EQ(s.sets[0].size(), 1u);
  EXPECT_EQ(s.sets[1][1].id(), "HOG-99-RT-19");  // right on all four of KNN-3's errors
  EXPECT_EQ(s.uncovered[0], 4);
  EXPECT_EQ(s.uncovered[1], 0);
  EXPECT_FALSE(selection_markdown(sel).empty());
}

}  // namespace
}  // namespace doorsim::ensemble
