#include <gtest/gtest.h>

#include <random>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/cross_validation.h"

namespace doorsim::ensemble {
namespace {

// Two Gaussian blobs in 6-D, 1.5 σ apart on every axis: separable far beyond chance.
void blobs(int n, std::uint64_t seed, cv::Mat& X, cv::Mat& y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n01;
  X.create(n, 6, CV_32F);
  y.create(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    const int label = i % 3 == 0 ? 1 : 0;  // 1/3 positives, like a one-vs-all problem
    y.at<int>(i) = label;
    for (int j = 0; j < 6; ++j) X.at<float>(i, j) = n01(rng) + (label ? 1.5f : 0.0f);
  }
}

TEST(Classifiers, AllThirteenBeatChanceByAWideMargin) {
  cv::Mat X, y, Xt, yt;
  blobs(300, 1, X, y);
  blobs(300, 2, Xt, yt);
  ASSERT_EQ(thesis_classifiers().size(), 13u);
  for (const ClassifierSpec& spec : thesis_classifiers()) {
    const BinaryClassifier c = BinaryClassifier::train(spec, X, y, 5);
    const cv::Mat p = c.predict(Xt);
    Confusion conf;
    for (int i = 0; i < Xt.rows; ++i) conf.add(yt.at<int>(i) == 1, p.at<int>(i) == 1);
    const Metrics m = compute_metrics(conf);
    EXPECT_GT(m.acc, 0.85) << spec.name();
    EXPECT_GT(m.f05, 0.75) << spec.name();
    EXPECT_EQ(classifier_from_name(spec.name())->name(), spec.name());
  }
  EXPECT_FALSE(classifier_from_name("NB").has_value());
}

TEST(Classifiers, ScoresArePositiveExactlyWhereOpenCvPredictsClassOne) {
  cv::Mat X, y, Xt, yt;
  blobs(240, 11, X, y);
  blobs(200, 12, Xt, yt);
  for (const ClassifierSpec& spec : thesis_classifiers()) {
    const BinaryClassifier c = BinaryClassifier::train(spec, X, y, 5);
    const cv::Mat s = c.scores(Xt);
    cv::Mat raw;
    c.model()->predict(Xt, raw);
    int informative = 0;
    for (int i = 0; i < Xt.rows; ++i) {
      const float v = s.at<float>(i);
      EXPECT_GE(v, -1.0f) << spec.name();
      EXPECT_LE(v, 1.0f) << spec.name();
      EXPECT_EQ(v > 0.0f, raw.at<float>(i) > 0.5f) << spec.name() << " sample " << i << " score " << v;
      informative += std::abs(v) < 0.999f;
    }
    // The scores are graded, not just ±1, for all but the hard-voting few.
    if (spec.family != ClassifierFamily::kKnn) EXPECT_GT(informative, 0) << spec.name();
    EXPECT_GT(c.memory_bytes(), 0u) << spec.name();
  }
}

TEST(Classifiers, TrainingIsRepeatable) {
  cv::Mat X, y;
  blobs(200, 3, X, y);
  for (const char* name : {"RT-7", "SVM-RBF", "ADA-REAL-2"}) {
    const auto spec = *classifier_from_name(name);
    const cv::Mat a = BinaryClassifier::train(spec, X, y, 9).predict(X);
    const cv::Mat b = BinaryClassifier::train(spec, X, y, 9).predict(X);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0.0) << name;
  }
}

TEST(CrossValidation, StratifiedFolds) {
  cv::Mat X, y;
  blobs(301, 4, X, y);
  const auto folds = stratified_folds(y, 10, 7);
  std::vector<int> pos(10, 0), all(10, 0);
  for (int i = 0; i < y.rows; ++i) {
    all[folds[i]]++;
    pos[folds[i]] += y.at<int>(i);
  }
  for (int f = 0; f < 10; ++f) {
    EXPECT_NEAR(all[f], 30.1, 1.0);
    EXPECT_NEAR(pos[f], 101 / 10.0, 1.0);
  }
  EXPECT_EQ(folds, stratified_folds(y, 10, 7));
}

TEST(CrossValidation, NothingLeaksFromTheValidationFold) {
  // Perturb the validation rows of fold 0 wildly: if normalization or PCA were fitted on them,
  // fold 0's training-part predictions (KNN distances in the normalized space) would change.
  cv::Mat X, y;
  blobs(200, 5, X, y);
  const auto spec = *classifier_from_name("KNN-3");
  const CvResult a = cross_validate(X, y, {}, 0.85, spec, 5, 11);
  const auto folds = grouped_stratified_folds(y, {}, 5, 11);
  cv::Mat Xp = X.clone();
  for (int i = 0; i < X.rows; ++i) {
    if (folds[i] == 0) {
      Xp.at<float>(i, 0) += 1000.0f;
      Xp.at<float>(i, 3) *= -50.0f;
    }
  }
  const CvResult b = cross_validate(Xp, y, {}, 0.85, spec, 5, 11);
  ASSERT_EQ(a.folds.size(), 5u);
  EXPECT_EQ(a.folds[0].train.tp, b.folds[0].train.tp);
  EXPECT_EQ(a.folds[0].train.fp, b.folds[0].train.fp);
  EXPECT_EQ(a.folds[0].train.fn, b.folds[0].train.fn);
  // … while the validation part of fold 0 does see its own (now absurd) values.
  EXPECT_NE(a.folds[0].validation.tp + a.folds[0].validation.tn, b.folds[0].validation.tp + b.folds[0].validation.tn);
  EXPECT_GT(a.mean.f05, 0.8);
  EXPECT_GE(a.stddev.f05, 0.0);
  // Misclassified images are reported by index.
  for (int i : a.misclassified) EXPECT_LT(i, X.rows);
}

}  // namespace
}  // namespace doorsim::ensemble
