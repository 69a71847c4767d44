#include "doorsim/ensemble/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {

std::vector<int> stratified_folds(const cv::Mat& labels, int k, std::uint64_t seed) {
  std::vector<int> fold(labels.rows, 0);
  for (int cls : {0, 1}) {
    std::vector<int> idx;
    for (int i = 0; i < labels.rows; ++i)
      if (labels.at<int>(i) == cls) idx.push_back(i);
    std::mt19937_64 rng(seed * 2 + static_cast<std::uint64_t>(cls));
    // Fisher–Yates with the engine's raw output (std::shuffle's use of it is unspecified).
    for (std::size_t i = idx.size(); i > 1; --i) std::swap(idx[i - 1], idx[rng() % i]);
    for (std::size_t i = 0; i < idx.size(); ++i) fold[idx[i]] = static_cast<int>(i % k);
  }
  return fold;
}

CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, double retained_variance,
                        const ClassifierSpec& spec, int k, std::uint64_t seed) {
  const std::vector<int> fold = stratified_folds(labels, k, seed);
  CvResult out;
  for (int f = 0; f < k; ++f) {
    std::vector<int> tr, va;
    for (int i = 0; i < features.rows; ++i) (fold[i] == f ? va : tr).push_back(i);
    if (tr.size() < 2 || va.empty()) continue;
    cv::Mat Xtr(static_cast<int>(tr.size()), features.cols, CV_32F), ytr(static_cast<int>(tr.size()), 1, CV_32S);
    cv::Mat Xva(static_cast<int>(va.size()), features.cols, CV_32F), yva(static_cast<int>(va.size()), 1, CV_32S);
    for (std::size_t i = 0; i < tr.size(); ++i) {
      features.row(tr[i]).copyTo(Xtr.row(static_cast<int>(i)));
      ytr.at<int>(static_cast<int>(i)) = labels.at<int>(tr[i]);
    }
    for (std::size_t i = 0; i < va.size(); ++i) {
      features.row(va[i]).copyTo(Xva.row(static_cast<int>(i)));
      yva.at<int>(static_cast<int>(i)) = labels.at<int>(va[i]);
    }
    // Normalization and PCA see the training folds only.
    const FeatureReduction reduction = FeatureReduction::fit(Xtr, retained_variance);
    const cv::Mat Rtr = reduction.apply(Xtr), Rva = reduction.apply(Xva);
    const BinaryClassifier clf = BinaryClassifier::train(spec, Rtr, ytr, seed + static_cast<std::uint64_t>(f));
    const cv::Mat ptr = clf.predict(Rtr), pva = clf.predict(Rva);
    FoldResult r;
    for (int i = 0; i < Rtr.rows; ++i) r.train.add(ytr.at<int>(i) == 1, ptr.at<int>(i) == 1);
    for (int i = 0; i < Rva.rows; ++i) {
      r.validation.add(yva.at<int>(i) == 1, pva.at<int>(i) == 1);
      if (yva.at<int>(i) != pva.at<int>(i)) r.misclassified.push_back(va[i]);
    }
    r.train_metrics = compute_metrics(r.train);
    r.validation_metrics = compute_metrics(r.validation);
    out.any_single_class = out.any_single_class || r.validation_metrics.single_class;
    out.misclassified.insert(out.misclassified.end(), r.misclassified.begin(), r.misclassified.end());
    out.folds.push_back(std::move(r));
  }
  std::sort(out.misclassified.begin(), out.misclassified.end());
  const double n = static_cast<double>(out.folds.size());
  auto stat = [&](double Metrics::*field) {
    double s = 0, s2 = 0;
    for (const auto& f : out.folds) {
      s += f.validation_metrics.*field;
      s2 += (f.validation_metrics.*field) * (f.validation_metrics.*field);
    }
    const double mean = n ? s / n : 0.0;
    return std::pair<double, double>{mean, n > 1 ? std::sqrt(std::max(0.0, (s2 - n * mean * mean) / (n - 1))) : 0.0};
  };
  for (double Metrics::*field : {&Metrics::ppv, &Metrics::tpr, &Metrics::acc, &Metrics::f1, &Metrics::f05}) {
    const auto [m, s] = stat(field);
    out.mean.*field = m;
    out.stddev.*field = s;
  }
  out.mean.single_class = out.any_single_class;
  return out;
}

}  // namespace doorsim::ensemble
