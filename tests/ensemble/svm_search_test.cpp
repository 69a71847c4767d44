#include <gtest/gtest.h>

#include <opencv2/ml.hpp>
#include <random>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/metrics.h"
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
    svm->setTermCriteria(svm_termination());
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

namespace {
// Two overlapping Gaussian classes: a third of the rows are inside the margin at a small C, so
// the SMO solver has thousands of multipliers to move to their bound before it converges.
void overlapping(int n, int dims, std::uint64_t seed, cv::Mat& X, cv::Mat& y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  X.create(n, dims, CV_32F);
  y.create(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    y.at<int>(i) = i % 2;
    for (int j = 0; j < dims; ++j) X.at<float>(i, j) = g(rng) + (j < 3 ? 0.6f * static_cast<float>(i % 2) : 0.0f);
  }
}

cv::Mat linear_svm_predictions(const cv::Mat& X, const cv::Mat& y, double c, const cv::TermCriteria& stop,
                               const cv::Mat& held) {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::LINEAR);
  svm->setC(c);
  svm->setTermCriteria(stop);
  svm->train(cv::ml::TrainData::create(X, cv::ml::ROW_SAMPLE, y));
  cv::Mat p;
  svm->predict(held, p);
  return p;
}

double agreement(const cv::Mat& a, const cv::Mat& b) {
  int same = 0;
  for (int i = 0; i < a.rows; ++i) same += std::lround(a.at<float>(i)) == std::lround(b.at<float>(i));
  return static_cast<double>(same) / a.rows;
}
}  // namespace

// Until session 12 the SVMs stopped after 2,000 SMO iterations: on the default dataset's 10,744
// training rows every linear C from 0.1 up gave the same held-out errors (the solver never got
// near a bound), and T0-HOG-75-SVM-LIN's inner folds counted 1,085–1,126 errors where the
// converged solver counts 653–665. The stopping rule now lets the solver finish.
TEST(SvmSearch, TheSolverConvergesOnThousandsOfOverlappingRows) {
  cv::Mat X, y, held, held_y;
  overlapping(6000, 10, 3, X, y);
  overlapping(2000, 10, 4, held, held_y);
  const BinaryClassifier trained =
      BinaryClassifier::train(*classifier_from_name("SVM-LIN"), X, y, 7);
  const double c = trained.model().dynamicCast<cv::ml::SVM>()->getC();
  const cv::TermCriteria converged{cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000000, 1e-6};
  const cv::Mat reference = linear_svm_predictions(X, y, c, converged, held);
  cv::Mat ours;
  trained.model()->predict(held, ours);
  EXPECT_GE(agreement(ours, reference), 0.995) << "C " << c;
  // The control: the old stopping rule is far from the converged answer on the same rows.
  const cv::Mat capped =
      linear_svm_predictions(X, y, c, {cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 2000, 1e-4}, held);
  EXPECT_LT(agreement(capped, reference), 0.98) << "C " << c;
}

namespace {
// One positive row in `every` (a type's few handles among the thousands of rows against it), the
// classes overlapping: an SVM that counts every row alike gives the positives up.
void rare_positives(int n, int every, std::uint64_t seed, cv::Mat& X, cv::Mat& y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  X.create(n, 6, CV_32F);
  y.create(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    const int label = i % every == 0;
    y.at<int>(i) = label;
    for (int j = 0; j < 6; ++j) X.at<float>(i, j) = g(rng) + (j < 2 ? 1.2f * static_cast<float>(label) : 0.0f);
  }
}

double recall_of_ones(const BinaryClassifier& c, const cv::Mat& X, const cv::Mat& y) {
  const cv::Mat p = c.predict(X);
  Confusion counts;
  for (int i = 0; i < y.rows; ++i) counts.add(y.at<int>(i) == 1, p.at<int>(i) == 1);
  return compute_metrics(counts).tpr;
}
}  // namespace

TEST(BalancedSvm, WeightsAreRowsOverTwiceEachClass) {
  cv::Mat y(10, 1, CV_32S, cv::Scalar(0));
  y.at<int>(3) = 1;
  y.at<int>(7) = 1;
  const cv::Mat w = balanced_class_weights(y);
  ASSERT_EQ(w.rows, 2);
  EXPECT_DOUBLE_EQ(w.at<double>(0), 10.0 / 16.0);
  EXPECT_DOUBLE_EQ(w.at<double>(1), 10.0 / 4.0);
  const cv::Mat none = balanced_class_weights(cv::Mat(4, 1, CV_32S, cv::Scalar(0)));
  EXPECT_DOUBLE_EQ(none.at<double>(1), 1.0);  // no positive rows: weight 1, not a division by 0
}

TEST(BalancedSvm, NamesRoundTripAndStayOutOfTheThesisGrid) {
  for (const std::string name : {"SVM-LIN-BAL", "SVM-RBF-BAL"}) {
    const auto s = classifier_from_name(name);
    ASSERT_TRUE(s) << name;
    EXPECT_TRUE(s->balanced);
    EXPECT_EQ(s->name(), name);
  }
  EXPECT_FALSE(classifier_from_name("SVM-LIN")->balanced);
  EXPECT_FALSE(classifier_from_name("KNN-3-BAL"));
  for (const auto& s : thesis_classifiers()) EXPECT_FALSE(s.balanced) << s.name();
}

// The reason for the balanced form: with one positive in 12, the plain SVM (and its search, which
// counts raw errors) answers "no" to most positives; weighting the classes finds most of them.
TEST(BalancedSvm, FindsRarePositivesThePlainSvmGivesUp) {
  cv::Mat X, y, held, held_y;
  rare_positives(1200, 12, 11, X, y);
  rare_positives(2400, 12, 12, held, held_y);
  for (const std::string family : {"SVM-LIN", "SVM-RBF"}) {
    const auto plain = BinaryClassifier::train(*classifier_from_name(family), X, y, 3);
    const auto balanced = BinaryClassifier::train(*classifier_from_name(family + "-BAL"), X, y, 3);
    const double r_plain = recall_of_ones(plain, held, held_y), r_balanced = recall_of_ones(balanced, held, held_y);
    EXPECT_LT(r_plain, 0.35) << family;
    EXPECT_GT(r_balanced, 0.6) << family;
  }
}

// OpenCV keeps a linear SVM's training support vectors beside the one vector it classifies with,
// and writes them: a third of the default ensemble's file. The member drops them and must still
// be the same decision function, bit for bit.
TEST(LinearSvm, DropsItsUncompressedSupportVectorsAndDecidesTheSame) {
  cv::Mat X, y, held, held_y;
  overlapping(600, 8, 21, X, y);
  overlapping(400, 8, 22, held, held_y);
  const BinaryClassifier trained = BinaryClassifier::train(*classifier_from_name("SVM-LIN"), X, y, 5);
  EXPECT_GT(trained.model().dynamicCast<cv::ml::SVM>()->getUncompressedSupportVectors().rows, 50);  // as trained
  const auto svm = trained.for_storage().model().dynamicCast<cv::ml::SVM>();
  EXPECT_EQ(svm->getUncompressedSupportVectors().rows, 0);
  EXPECT_EQ(svm->getSupportVectors().rows, 1);
  auto plain = cv::ml::SVM::create();
  plain->setType(cv::ml::SVM::C_SVC);
  plain->setKernel(cv::ml::SVM::LINEAR);
  plain->setC(svm->getC());
  plain->setTermCriteria(svm_termination());
  plain->train(cv::ml::TrainData::create(X, cv::ml::ROW_SAMPLE, y));
  ASSERT_GT(plain->getUncompressedSupportVectors().rows, 50);  // what OpenCV would have written
  cv::Mat ours, theirs;
  svm->predict(held, ours, cv::ml::StatModel::RAW_OUTPUT);
  plain->predict(held, theirs, cv::ml::StatModel::RAW_OUTPUT);
  ASSERT_EQ(ours.rows, theirs.rows);
  for (int i = 0; i < ours.rows; ++i) EXPECT_EQ(ours.at<float>(i), theirs.at<float>(i)) << i;
}
