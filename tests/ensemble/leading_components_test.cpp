// The leading principal axes by subspace iteration against the exact eigendecomposition.
#include "doorsim/ensemble/leading_components.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Dense>
#include <random>

#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {
namespace {

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// n rows of d features whose covariance has a slowly falling spectrum (λ_i ∝ (i + 1)^-0.7, as
// HOG's does), in random axes, columns centred.
cv::Mat slow_spectrum_rows(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  Eigen::MatrixXf R(d, d);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) R(i, j) = g(rng);
  const Eigen::MatrixXf axes = Eigen::HouseholderQR<Eigen::MatrixXf>(R).householderQ();
  RowMajor Z(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) Z(i, j) = g(rng) * std::pow(static_cast<float>(j + 1), -0.35f);
  Z = Z * axes.transpose();
  Z.rowwise() -= Z.colwise().mean();
  cv::Mat out(n, d, CV_32F);
  Eigen::Map<RowMajor>(out.ptr<float>(), n, d) = Z;
  return out;
}

TEST(LeadingComponents, KeepTheVarianceAskedWithTheTopAxes) {
  const cv::Mat rows = slow_spectrum_rows(1500, 700, 3);
  const Eigen::Map<const RowMajor> Z(rows.ptr<float>(), rows.rows, rows.cols);
  const Eigen::MatrixXf C = (Z.transpose() * Z) / static_cast<float>(rows.rows);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> exact(C);
  const Eigen::VectorXf lambda = exact.eigenvalues().reverse();
  const Eigen::MatrixXf E = exact.eigenvectors().rowwise().reverse();
  std::vector<double> spectrum(lambda.data(), lambda.data() + lambda.size());
  const int exact_k = retained_components(spectrum, 0.75);

  const LeadingComponents lc = leading_components(rows, 0.75);
  const int k = lc.axes.rows;
  ASSERT_EQ(static_cast<int>(lc.variances.size()), k);
  EXPECT_NEAR(lc.total_variance, C.trace(), 1e-3 * C.trace());
  // The variance kept is the variance along the axes returned, and at least what was asked.
  const Eigen::Map<const RowMajor> A(lc.axes.ptr<float>(), k, rows.cols);
  EXPECT_LT((A * A.transpose() - Eigen::MatrixXf::Identity(k, k)).cwiseAbs().maxCoeff(), 1e-4f);
  const double kept = (Z * A.transpose()).squaredNorm() / rows.rows;
  double claimed = 0;
  for (double v : lc.variances) claimed += v;
  EXPECT_NEAR(kept, claimed, 1e-3 * claimed);
  EXPECT_GE(kept, 0.75 * lc.total_variance * (1 - 1e-4));
  // Close to the exact count (the spectrum falls slowly: the last axes are the hardest), and the
  // exact top axes lie in the span found: it holds 98.5% of their variance.
  EXPECT_GE(k, exact_k);
  EXPECT_LE(k, exact_k + exact_k / 50 + 1);
  double exact_top = 0, captured = 0;
  for (int i = 0; i < exact_k; ++i) {
    exact_top += lambda[i];
    captured += lambda[i] * (A * E.col(i)).squaredNorm();
  }
  EXPECT_GT(captured, 0.985 * exact_top);  // 0.9835 with 3 power iterations, 0.9899 with 5
}

TEST(LeadingComponents, TheSameAxesWhateverTheThreadCount) {
  const cv::Mat rows = slow_spectrum_rows(600, 500, 4);
  const LeadingComponents two = leading_components(rows, 0.6, 9);
  LeadingComponents one;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    one = leading_components(rows, 0.6, 9);
  }
  ASSERT_EQ(one.axes.size(), two.axes.size());
  EXPECT_EQ(cv::norm(one.axes, two.axes, cv::NORM_INF), 0.0);
  EXPECT_EQ(one.variances, two.variances);
}

TEST(LeadingComponents, FeatureReductionUsesThemWhenAskedAboveTheExactLimit) {
  // More rows and features than the exact solver is kept for: a rank-40 signal plus faint noise.
  const int n = FeatureReduction::kExactEigenLimit + 60, d = FeatureReduction::kExactEigenLimit + 40;
  std::mt19937 rng(6);
  std::normal_distribution<float> g;
  RowMajor basis(40, d), coeff(n, 40);
  for (int i = 0; i < basis.size(); ++i) basis.data()[i] = g(rng);
  for (int i = 0; i < coeff.size(); ++i) coeff.data()[i] = g(rng);
  RowMajor X = coeff * basis;
  for (int i = 0; i < X.size(); ++i) X.data()[i] += 0.01f * g(rng);
  cv::Mat rows(n, d, CV_32F);
  Eigen::Map<RowMajor>(rows.ptr<float>(), n, d) = X;
  const FeatureReduction r = FeatureReduction::fit(rows, 0.9, PcaSolver::kLeading);
  EXPECT_TRUE(r.uses_pca());
  EXPECT_GT(r.output_dim(), 1);
  EXPECT_LE(r.output_dim(), 40);  // the signal's rank holds far more than 90%
  const cv::Mat Y = r.apply(rows);
  EXPECT_EQ(Y.cols, r.output_dim());
}

}  // namespace
}  // namespace doorsim::ensemble
