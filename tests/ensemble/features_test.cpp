#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "doorsim/ensemble/features.h"
#include "doorsim/ensemble/metrics.h"
#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {
namespace {

// A shadow-image-like test picture: black door, a white lever-shaped hole.
cv::Mat lever_image() {
  cv::Mat img(150, 150, CV_8UC1, cv::Scalar(0));
  cv::rectangle(img, {40, 70}, {110, 80}, cv::Scalar(255), cv::FILLED);
  cv::circle(img, {105, 75}, 12, cv::Scalar(255), cv::FILLED);
  return img;
}

TEST(Features, LengthsAsInTheThesis) {
  const cv::Mat img = lever_image();
  EXPECT_EQ(hog_features(img).cols, 8100);
  EXPECT_EQ(canny_pixel_features(img).cols, 10000);
  EXPECT_EQ(covariance_subwindows().size(), 36u);
  EXPECT_EQ(covariance_features(img).cols, 1296);  // 36 sub-windows × 36 values (8×8 SPD)
  for (FeatureKind k : {FeatureKind::kHog, FeatureKind::kCovariance, FeatureKind::kCannyPixels}) {
    const cv::Mat f = extract_features(img, k);
    EXPECT_EQ(f.cols, feature_length(k)) << to_string(k);
    EXPECT_EQ(f.rows, 1);
    EXPECT_EQ(f.type(), CV_32F);
    EXPECT_TRUE(cv::checkRange(f)) << to_string(k);
    EXPECT_EQ(feature_from_string(to_string(k)), k);
  }
  EXPECT_FALSE(feature_from_string("SIFT").has_value());
}

TEST(Features, DifferentImagesDifferentFeatures) {
  const cv::Mat a = lever_image();
  cv::Mat b(150, 150, CV_8UC1, cv::Scalar(0));
  cv::circle(b, {75, 75}, 20, cv::Scalar(255), cv::FILLED);  // a knob
  for (FeatureKind k : {FeatureKind::kHog, FeatureKind::kCovariance, FeatureKind::kCannyPixels}) {
    EXPECT_GT(cv::norm(extract_features(a, k), extract_features(b, k)), 1e-3) << to_string(k);
    EXPECT_EQ(cv::norm(extract_features(a, k), extract_features(a.clone(), k)), 0.0) << to_string(k);
  }
}

// HOGH and COVH read a candidate's height image, the second channel of a two-channel input; the
// shadow features read the first, so a two-channel input gives them what the shadow image alone
// does. A shadow image alone cannot give a height feature.
TEST(Features, HeightFeaturesReadTheSecondChannel) {
  const cv::Mat shadow = lever_image();
  cv::Mat knob(150, 150, CV_8UC1, cv::Scalar(1)), bar(150, 150, CV_8UC1, cv::Scalar(1));
  cv::circle(knob, {75, 75}, 20, cv::Scalar(255), cv::FILLED);
  cv::rectangle(bar, {40, 70}, {110, 80}, cv::Scalar(200), cv::FILLED);
  const cv::Mat a = candidate_channels(shadow, knob), b = candidate_channels(shadow, bar);
  ASSERT_EQ(a.type(), CV_8UC2);
  for (FeatureKind k : {FeatureKind::kHeightHog, FeatureKind::kHeightCovariance}) {
    EXPECT_TRUE(uses_height(k));
    EXPECT_EQ(feature_from_string(to_string(k)), k);
    const cv::Mat f = extract_features(a, k);
    EXPECT_EQ(f.cols, feature_length(k)) << to_string(k);
    EXPECT_TRUE(cv::checkRange(f)) << to_string(k);
    EXPECT_GT(cv::norm(f, extract_features(b, k)), 1e-3) << to_string(k);  // the heights differ
    EXPECT_THROW(extract_features(shadow, k), std::invalid_argument) << to_string(k);
  }
  EXPECT_EQ(cv::norm(extract_features(a, FeatureKind::kHeightHog), hog_features(knob)), 0.0);
  for (FeatureKind k : {FeatureKind::kHog, FeatureKind::kCovariance, FeatureKind::kCannyPixels}) {
    EXPECT_FALSE(uses_height(k));
    EXPECT_EQ(cv::norm(extract_features(a, k), extract_features(shadow, k)), 0.0) << to_string(k);
    EXPECT_EQ(cv::norm(extract_features(a, k), extract_features(b, k)), 0.0) << to_string(k);
  }
  EXPECT_THROW(candidate_channels(shadow, cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
}

TEST(Covariance, SpdBeforeTheLogAndTheMappingRoundTrips) {
  // Random SPD matrices: log then exp returns them, and vec/unvec is exact and norm-preserving.
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 5; ++trial) {
    cv::Mat A(8, 8, CV_64F);
    for (int i = 0; i < 64; ++i) A.at<double>(i) = n01(rng);
    const cv::Mat C = A * A.t() + 0.1 * cv::Mat::eye(8, 8, CV_64F);
    cv::Mat values;
    cv::eigen(C, values);
    double min_eig = 1e9;
    for (int i = 0; i < values.rows; ++i) min_eig = std::min(min_eig, values.at<double>(i));
    ASSERT_GT(min_eig, 0.0);
    const cv::Mat L = spd_log(C);
    EXPECT_LT(cv::norm(sym_exp(L), C, cv::NORM_INF), 1e-8);
    const cv::Mat v = vec_sym(L);
    EXPECT_EQ(v.cols, 36);
    EXPECT_LT(cv::norm(unvec_sym(v, 8), L, cv::NORM_INF), 1e-12);
    EXPECT_NEAR(cv::norm(v), cv::norm(L), 1e-9);
  }
}

TEST(Metrics, AgainstHandComputedConfusions) {
  Confusion c;
  c.tp = 8;
  c.fp = 2;
  c.tn = 85;
  c.fn = 5;
  const Metrics m = compute_metrics(c);
  EXPECT_DOUBLE_EQ(m.ppv, 0.8);          // TP/(TP+FP), the erratum
  EXPECT_NEAR(m.tpr, 8.0 / 13.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.acc, 0.93);
  EXPECT_NEAR(m.f1, 2 * 0.8 * (8.0 / 13) / (0.8 + 8.0 / 13), 1e-12);
  EXPECT_NEAR(m.f05, 1.25 * 0.8 * (8.0 / 13) / (0.25 * 0.8 + 8.0 / 13), 1e-12);
  EXPECT_FALSE(m.single_class);
  Confusion none;  // never predicts positive
  none.tn = 90;
  none.fn = 10;
  const Metrics n = compute_metrics(none);
  EXPECT_TRUE(n.single_class);
  EXPECT_EQ(n.f05, 0.0);
  EXPECT_EQ(n.ppv, 0.0);
  EXPECT_DOUBLE_EQ(n.acc, 0.9);
  Confusion all;  // always positive
  all.tp = 10;
  all.fp = 90;
  const Metrics a = compute_metrics(all);
  EXPECT_TRUE(a.single_class);
  EXPECT_EQ(a.f05, 0.0);
  EXPECT_DOUBLE_EQ(a.tpr, 1.0);
  EXPECT_EQ(compute_metrics(Confusion{}).acc, 0.0);  // empty: no division by zero
  Confusion perfect;
  perfect.tp = 5;
  perfect.tn = 5;
  EXPECT_DOUBLE_EQ(compute_metrics(perfect).f05, 1.0);
}

TEST(Pca, ComponentCountFromTheSpectrum) {
  const std::vector<double> spectrum = {50, 30, 15, 4, 1};
  EXPECT_EQ(retained_components(spectrum, 0.75), 2);
  EXPECT_EQ(retained_components(spectrum, 0.85), 3);
  EXPECT_EQ(retained_components(spectrum, 0.99), 4);
  EXPECT_EQ(retained_components(spectrum, 1.0), 5);
}

TEST(Pca, FittedReductionKeepsWhatTheDataImplies) {
  // Four features from two independent signals: x0 = x1 = a, x2 = x3 = b with b much smaller
  // variance before normalization. After z-scoring the spectrum is {2, 2, 0, 0}: one component
  // holds 50%, two hold 100%.
  std::mt19937 rng(5);
  std::normal_distribution<float> n01;
  cv::Mat X(400, 4, CV_32F);
  for (int i = 0; i < X.rows; ++i) {
    const float a = n01(rng), b = 0.01f * n01(rng);
    X.at<float>(i, 0) = a;
    X.at<float>(i, 1) = a;
    X.at<float>(i, 2) = b;
    X.at<float>(i, 3) = b;
  }
  EXPECT_EQ(FeatureReduction::fit(X, 0.40).output_dim(), 1);
  EXPECT_EQ(FeatureReduction::fit(X, 0.75).output_dim(), 2);
  EXPECT_EQ(FeatureReduction::fit(X, 1.0).output_dim(), 4);  // 100%: normalization only
  const FeatureReduction r = FeatureReduction::fit(X, 0.99);
  const cv::Mat Y = r.apply(X);
  EXPECT_EQ(Y.cols, 2);
  // Round trip through a FileStorage.
  cv::FileStorage out("doorsim_pca.yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  r.write(out, "reduction");
  const std::string text = out.releaseAndGetString();
  cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  const FeatureReduction back = FeatureReduction::read(in["reduction"]);
  EXPECT_EQ(cv::norm(back.apply(X), Y, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace doorsim::ensemble
