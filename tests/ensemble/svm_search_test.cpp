#include <gtest/gtest.h>

#include <opencv2/ml.hpp>
#include <random>

#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/svm_search.h"

using namespace doorsim::ensemble;

namespace {
// A ring inside a shell in the first two of `dims` values (the rest noise): only a kernel of the
// right width separates it, so the search has something to find.
void ring(int n, int dims, cv::Mat& X, cv::Mat& y) {
  std::mt19937_64 rng(5);
  std::normal_distribution<float> g(0.0f, 1.0f);
  X.create(n, dims, CV_32F);
  y.create(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    const int label = i % 2;
    const float radius = label ? 1.0f : 2.2f, angle = 0.7f * static_cast<float>(i);
    X.at<float>(i, 0) = radius * std::cos(angle) + 0.35f * g(rng);
    X.at<float>(i, 1) = radius * std::sin(angle) + 0.35f * g(rng);
    for (int j = 2; j < dims; ++j) X.at<float>(i, j) = 0.3f * g(rng);
    y.at<int>(i) = label;
  }
}

// What trainAuto does, pair by pair, with OpenCV's own kernels on the feature vectors and the
// same inner folds.
int direct_errors(SvmKernel kernel, const cv::Mat& X, const cv::Mat& y, double c, double gamma, int folds,
                  std::uint64_t seed) {
  const auto fold = grouped_stratified_folds(y, {}, folds, seed);
  int errors = 0;
  for (int f = 0; f < folds; ++f) {
    cv::Mat xt, yt, xh, yh;
    for (int i = 0; i < X.rows; ++i) {
      (fold[i] == f ? xh : xt).push_back(X.row(i));
      (fold[i] == f ? yh : yt).push_back(y.at<int>(i));
    }
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(kernel == SvmKernel::kRbf ? cv::ml::SVM::RBF : cv::ml::SVM::LINEAR);
    svm->setC(c);
    svm->setGamma(gamma);
    svm->setTermCriteria({cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 2000, 1e-4});
    svm->train(cv::ml::TrainData::create(xt, cv::ml::ROW_SAMPLE, yt));
    cv::Mat p;
    svm->predict(xh, p);
    for (int i = 0; i < p.rows; ++i) errors += std::lround(p.at<float>(i)) != yh.at<int>(i);
  }
  return errors;
}
}  // namespace

TEST(SvmSearch, GridsAreTheBoundedOnes) {
  EXPECT_EQ(svm_c_values(SvmKernel::kRbf), (std::vector<double>{0.1, 1, 10, 100, 1000}));
  EXPECT_EQ(svm_c_values(SvmKernel::kLinear).size(), 6u);
  const auto g = svm_gamma_values(SvmKernel::kRbf, 50);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_DOUBLE_EQ(g[1], 1.0 / 50);
  EXPECT_EQ(svm_gamma_values(SvmKernel::kLinear, 50), std::vector<double>{1.0});
}

TEST(SvmSearch, LookedUpKernelsGiveTheErrorsOfOpenCvsOwn) {
  cv::Mat X, y;
  ring(240, 6, X, y);
  for (SvmKernel kernel : {SvmKernel::kRbf, SvmKernel::kLinear}) {
    const auto cs = svm_c_values(kernel);
    const auto gs = svm_gamma_values(kernel, X.cols);
    const SvmParameters best = search_svm_parameters(kernel, X, y, cs, gs, 3, 4);
    // The chosen pair's count is what OpenCV's own kernel gives on the same folds, and no pair
    // does better with it (up to one row decided by float rounding).
    EXPECT_NEAR(best.errors, direct_errors(kernel, X, y, best.c, best.gamma, 3, 4), 1);
    for (double g : gs)
      for (double c : cs) EXPECT_GE(direct_errors(kernel, X, y, c, g, 3, 4), best.errors - 1) << c << " " << g;
  }
}

TEST(SvmSearch, FindsAKernelThatSeparatesTheRing) {
  cv::Mat X, y;
  ring(240, 6, X, y);
  const SvmParameters rbf = search_svm_parameters(SvmKernel::kRbf, X, y, svm_c_values(SvmKernel::kRbf),
                                                  svm_gamma_values(SvmKernel::kRbf, X.cols), 3, 4);
  const SvmParameters lin = search_svm_parameters(SvmKernel::kLinear, X, y, svm_c_values(SvmKernel::kLinear),
                                                  svm_gamma_values(SvmKernel::kLinear, X.cols), 3, 4);
  EXPECT_LT(rbf.errors, 24);   // under 10% of 240 held-out rows
  EXPECT_GT(lin.errors, 80);   // a line cannot separate a ring from its shell
  EXPECT_EQ(rbf.errors, search_svm_parameters(SvmKernel::kRbf, X, y, svm_c_values(SvmKernel::kRbf),
                                              svm_gamma_values(SvmKernel::kRbf, X.cols), 3, 4).errors);
}
