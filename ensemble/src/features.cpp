#include "doorsim/ensemble/features.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

namespace doorsim::ensemble {
namespace {

constexpr int kCovWindow = 99;
constexpr int kCovFeatures = 8;
// Keeps covariances of flat regions (a white hole, a black door) positive definite.
constexpr double kCovRegularizer = 1e-4;

// The channel a feature reads: the shadow image (a CV_8UC1 input, or a CV_8UC2's first channel) or
// the height image (a CV_8UC2's second).
cv::Mat channel_for(const cv::Mat& image, FeatureKind kind) {
  if (uses_height(kind)) {
    if (image.type() != CV_8UC2) throw std::invalid_argument(to_string(kind) + " needs the candidate's height image (a two-channel input)");
    cv::Mat height;
    cv::extractChannel(image, height, 1);
    return height;
  }
  if (image.type() != CV_8UC2) return image;
  cv::Mat shadow;
  cv::extractChannel(image, shadow, 0);
  return shadow;
}

cv::Mat resized(const cv::Mat& image, int size) {
  CV_Assert(image.type() == CV_8UC1 && !image.empty());
  cv::Mat out;
  if (image.rows == size && image.cols == size) return image;
  cv::resize(image, out, {size, size}, 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

std::string to_string(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::kHog: return "HOG";
    case FeatureKind::kCovariance: return "COV";
    case FeatureKind::kCannyPixels: return "PIX";
    case FeatureKind::kHeightHog: return "HOGH";
    case FeatureKind::kHeightCovariance: return "COVH";
  }
  return "?";
}

bool uses_height(FeatureKind kind) { return kind == FeatureKind::kHeightHog || kind == FeatureKind::kHeightCovariance; }

cv::Mat candidate_channels(const cv::Mat& shadow, const cv::Mat& height) {
  if (shadow.type() != CV_8UC1 || height.type() != CV_8UC1 || shadow.size() != height.size()) {
    throw std::invalid_argument("a candidate's shadow and height images must both be 8-bit grey and of one size");
  }
  cv::Mat both;
  cv::merge(std::vector<cv::Mat>{shadow, height}, both);
  return both;
}

std::optional<FeatureKind> feature_from_string(const std::string& name) {
  for (FeatureKind k : {FeatureKind::kHog, FeatureKind::kCovariance, FeatureKind::kCannyPixels, FeatureKind::kHeightHog,
                        FeatureKind::kHeightCovariance}) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

int feature_length(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::kHog:
    case FeatureKind::kHeightHog: return 8100;
    case FeatureKind::kCovariance:
    case FeatureKind::kHeightCovariance: return 36 * kCovFeatures * (kCovFeatures + 1) / 2;
    case FeatureKind::kCannyPixels: return 100 * 100;
  }
  return 0;
}

cv::Mat feature_matrix(const std::vector<cv::Mat>& images, FeatureKind kind) {
  cv::Mat X(static_cast<int>(images.size()), feature_length(kind), CV_32F);
  tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t i) {
    extract_features(images[i], kind).copyTo(X.row(static_cast<int>(i)));
  });
  return X;
}

cv::Mat extract_features(const cv::Mat& image, FeatureKind kind) {
  const cv::Mat one = channel_for(image, kind);
  switch (kind) {
    case FeatureKind::kHog:
    case FeatureKind::kHeightHog: return hog_features(one);
    case FeatureKind::kCovariance:
    case FeatureKind::kHeightCovariance: return covariance_features(one);
    case FeatureKind::kCannyPixels: return canny_pixel_features(one);
  }
  return {};
}

cv::Mat hog_features(const cv::Mat& image) {
  static const cv::HOGDescriptor hog({128, 128}, {16, 16}, {8, 8}, {8, 8}, 9);
  std::vector<float> values;
  hog.compute(resized(image, 128), values);
  return cv::Mat(values, true).reshape(1, 1);
}

cv::Mat canny_pixel_features(const cv::Mat& image) {
  cv::Mat edges;
  cv::Canny(resized(image, 100), edges, 50, 150);
  cv::Mat out;
  edges.reshape(1, 1).convertTo(out, CV_32F, 1.0 / 255.0);
  return out;
}

std::vector<cv::Rect> covariance_subwindows() {
  std::vector<cv::Rect> rects;
  for (int w : {33, 66, 99})
    for (int h : {33, 66, 99})
      for (int y = 0; y + h <= kCovWindow; y += 33)
        for (int x = 0; x + w <= kCovWindow; x += 33) rects.emplace_back(x, y, w, h);
  return rects;
}

cv::Mat spd_log(const cv::Mat& C) {
  cv::Mat values, vectors;
  cv::eigen(C, values, vectors);  // rows of `vectors` are eigenvectors
  cv::Mat logs = values.clone();
  for (int i = 0; i < logs.rows; ++i) logs.at<double>(i) = std::log(std::max(values.at<double>(i), 1e-12));
  return vectors.t() * cv::Mat::diag(logs) * vectors;
}

cv::Mat sym_exp(const cv::Mat& L) {
  cv::Mat values, vectors;
  cv::eigen(L, values, vectors);
  cv::Mat exps = values.clone();
  for (int i = 0; i < exps.rows; ++i) exps.at<double>(i) = std::exp(values.at<double>(i));
  return vectors.t() * cv::Mat::diag(exps) * vectors;
}

cv::Mat vec_sym(const cv::Mat& S) {
  const int d = S.rows;
  cv::Mat v(1, d * (d + 1) / 2, CV_64F);
  int k = 0;
  for (int i = 0; i < d; ++i)
    for (int j = i; j < d; ++j) v.at<double>(k++) = (i == j ? 1.0 : std::sqrt(2.0)) * S.at<double>(i, j);
  return v;
}

cv::Mat unvec_sym(const cv::Mat& v, int d) {
  cv::Mat S(d, d, CV_64F);
  int k = 0;
  for (int i = 0; i < d; ++i)
    for (int j = i; j < d; ++j) {
      const double value = v.at<double>(k++) / (i == j ? 1.0 : std::sqrt(2.0));
      S.at<double>(i, j) = value;
      S.at<double>(j, i) = value;
    }
  return S;
}

cv::Mat covariance_features(const cv::Mat& image) {
  cv::Mat I;
  resized(image, kCovWindow).convertTo(I, CV_64F, 1.0 / 255.0);
  cv::Mat Ix, Iy, Ixx, Iyy;
  cv::Sobel(I, Ix, CV_64F, 1, 0, 3);
  cv::Sobel(I, Iy, CV_64F, 0, 1, 3);
  cv::Sobel(I, Ixx, CV_64F, 2, 0, 3);
  cv::Sobel(I, Iyy, CV_64F, 0, 2, 3);
  // Per-pixel features, scaled to comparable ranges.
  std::vector<cv::Mat> f(kCovFeatures);
  for (auto& m : f) m.create(kCovWindow, kCovWindow, CV_64F);
  for (int y = 0; y < kCovWindow; ++y) {
    for (int x = 0; x < kCovWindow; ++x) {
      const double ix = std::abs(Ix.at<double>(y, x)), iy = std::abs(Iy.at<double>(y, x));
      f[0].at<double>(y, x) = static_cast<double>(x) / kCovWindow;
      f[1].at<double>(y, x) = static_cast<double>(y) / kCovWindow;
      f[2].at<double>(y, x) = ix;
      f[3].at<double>(y, x) = iy;
      f[4].at<double>(y, x) = std::sqrt(ix * ix + iy * iy);
      f[5].at<double>(y, x) = std::abs(Ixx.at<double>(y, x));
      f[6].at<double>(y, x) = std::abs(Iyy.at<double>(y, x));
      f[7].at<double>(y, x) = std::atan2(ix, iy + 1e-9) / (M_PI / 2);
    }
  }
  // Integral images of every feature and every product (Tuzel et al.'s fast covariance).
  std::vector<cv::Mat> P(kCovFeatures), Q(kCovFeatures * kCovFeatures);
  for (int i = 0; i < kCovFeatures; ++i) cv::integral(f[i], P[i], CV_64F);
  for (int i = 0; i < kCovFeatures; ++i)
    for (int j = i; j < kCovFeatures; ++j) cv::integral(f[i].mul(f[j]), Q[i * kCovFeatures + j], CV_64F);
  auto box = [](const cv::Mat& S, const cv::Rect& r) {
    return S.at<double>(r.y + r.height, r.x + r.width) - S.at<double>(r.y, r.x + r.width) -
           S.at<double>(r.y + r.height, r.x) + S.at<double>(r.y, r.x);
  };
  const int per = kCovFeatures * (kCovFeatures + 1) / 2;
  const auto rects = covariance_subwindows();
  cv::Mat out(1, static_cast<int>(rects.size()) * per, CV_32F);
  for (std::size_t w = 0; w < rects.size(); ++w) {
    const cv::Rect& r = rects[w];
    const double n = static_cast<double>(r.area());
    cv::Mat C(kCovFeatures, kCovFeatures, CV_64F);
    for (int i = 0; i < kCovFeatures; ++i) {
      for (int j = i; j < kCovFeatures; ++j) {
        const double c = (box(Q[i * kCovFeatures + j], r) - box(P[i], r) * box(P[j], r) / n) / (n - 1);
        C.at<double>(i, j) = C.at<double>(j, i) = c;
      }
      C.at<double>(i, i) += kCovRegularizer;
    }
    const cv::Mat v = vec_sym(spd_log(C));
    for (int k = 0; k < per; ++k) out.at<float>(0, static_cast<int>(w) * per + k) = static_cast<float>(v.at<double>(k));
  }
  return out;
}

}  // namespace doorsim::ensemble
