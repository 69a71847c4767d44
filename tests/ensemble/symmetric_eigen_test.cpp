// LAPACK's symmetric eigensolver (the exact PCA's) against Eigen's, and the PCA fitted with only
// the components a retained variance needs.
#include "doorsim/ensemble/symmetric_eigen.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <stdexcept>

#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {
namespace {

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A covariance with distinct, slowly falling eigenvalues λ_i = (i + 1)^-0.7 in random axes.
Eigen::MatrixXf slow_spectrum_covariance(int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  Eigen::MatrixXf R(d, d);
  for (int i = 0; i < R.size(); ++i) R.data()[i] = g(rng);
  const Eigen::MatrixXf Q = Eigen::HouseholderQR<Eigen::MatrixXf>(R).householderQ();
  Eigen::VectorXf lambda(d);
  for (int i = 0; i < d; ++i) lambda[i] = std::pow(static_cast<float>(i + 1), -0.7f);
  return Q * lambda.asDiagonal() * Q.transpose();
}

cv::Mat random_rows(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  cv::Mat out(n, d, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) out.at<float>(i, j) = g(rng) * std::pow(static_cast<float>(j + 1), -0.5f) + 0.3f * g(rng) * (j % 7 == 0);
  return out;
}

TEST(SymmetricEigen, TheLeadingPairsAreEigensFullSolversUpToSign) {
  const int d = 300, k = 40;
  const Eigen::MatrixXf C = slow_spectrum_covariance(d, 5);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> reference(C);
  const Eigen::VectorXf ref_values = reference.eigenvalues().reverse();
  const Eigen::MatrixXf ref_vectors = reference.eigenvectors().rowwise().reverse();
  Eigen::MatrixXf a = C;
  Eigen::VectorXf seen;
  const SymmetricEigen es = symmetric_eigen(a, [&](const Eigen::VectorXf& v) {
    seen = v;
    return k;
  });
  ASSERT_EQ(seen.size(), d);  // every eigenvalue, before the vectors are chosen
  for (int i = 1; i < d; ++i) EXPECT_GE(seen[i - 1], seen[i]);
  ASSERT_EQ(es.values.size(), d);
  ASSERT_EQ(es.vectors.rows(), d);
  ASSERT_EQ(es.vectors.cols(), k);
  EXPECT_LT((es.values - ref_values).cwiseAbs().maxCoeff(), 1e-5f);
  for (int j = 0; j < k; ++j) {
    const auto v = es.vectors.col(j);
    EXPECT_NEAR(v.norm(), 1.0f, 1e-5f);
    EXPECT_GT(std::abs(v.dot(ref_vectors.col(j))), 1.0f - 1e-4f) << "eigenvector " << j;
    EXPECT_LT((C * v - es.values[j] * v).norm(), 1e-5f);
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(v(largest), 0.0f);  // the sign convention
  }
  EXPECT_LT((es.vectors.transpose() * es.vectors - Eigen::MatrixXf::Identity(k, k)).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(SymmetricEigen, OnlyTheVectorsAskedAndFailuresAreErrors) {
  const Eigen::MatrixXf C = slow_spectrum_covariance(60, 2);
  Eigen::MatrixXf a = C;
  EXPECT_EQ(symmetric_eigen(a, [](const Eigen::VectorXf&) { return 0; }).vectors.cols(), 0);
  a = C;
  EXPECT_EQ(symmetric_eigen(a, [](const Eigen::VectorXf& v) { return static_cast<int>(v.size()); }).vectors.cols(), 60);
  Eigen::MatrixXf not_square(4, 3);
  EXPECT_THROW(symmetric_eigen(not_square, [](const Eigen::VectorXf&) { return 1; }), std::invalid_argument);
  Eigen::MatrixXf nan = C;
  nan(3, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(symmetric_eigen(nan, [](const Eigen::VectorXf&) { return 1; }), std::invalid_argument);
}

TEST(Pca, ComponentsFittedForTheLargestVarianceServeEverySmallerOne) {
  const cv::Mat rows = random_rows(500, 120, 8);
  const FeatureReduction all = FeatureReduction::fit_all_components(rows);
  const FeatureReduction part = FeatureReduction::fit_components(rows, 0.8);
  EXPECT_LT(part.output_dim(), all.output_dim());
  for (double rv : {0.8, 0.6, 0.3}) {
    const FeatureReduction a = all.truncated(rv), p = part.truncated(rv);
    ASSERT_EQ(p.output_dim(), a.output_dim()) << rv;  // the fraction is of the whole spectrum
    const cv::Mat ya = a.apply(rows), yp = p.apply(rows);
    EXPECT_LT(cv::norm(ya, yp, cv::NORM_INF), 1e-3 * cv::norm(ya, cv::NORM_INF)) << rv;
  }
  EXPECT_THROW(part.truncated(0.95), std::logic_error);  // needs components it never computed
  EXPECT_FALSE(part.truncated(1.0).uses_pca());          // fewer features than rows: the identity
  // More features than rows: 100% is every component the rows span, so it must be fitted for.
  const cv::Mat wide = random_rows(40, 90, 9);
  EXPECT_EQ(FeatureReduction::fit_components(wide, 1.0).truncated(1.0).output_dim(), 39);
  EXPECT_THROW(FeatureReduction::fit_components(wide, 0.5).truncated(1.0), std::logic_error);
}

TEST(Pca, TheSameAxesWhetherFitsRunAloneOrSideBySide) {
  const cv::Mat rows = random_rows(400, 150, 3), other = random_rows(380, 150, 4);
  FeatureReduction alone;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    alone = FeatureReduction::fit(rows, 0.75);
  }
  FeatureReduction together, second;
  tbb::parallel_invoke([&] { together = FeatureReduction::fit(rows, 0.75); }, [&] { second = FeatureReduction::fit(other, 0.75); });
  ASSERT_EQ(alone.output_dim(), together.output_dim());
  EXPECT_EQ(cv::norm(alone.apply(rows), together.apply(rows), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace doorsim::ensemble
