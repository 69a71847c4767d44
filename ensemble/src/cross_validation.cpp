#include "doorsim/ensemble/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <tbb/parallel_for.h>

#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {

std::vector<int> stratified_folds(const cv::Mat& labels, int k, std::uint64_t seed) {
  std::vector<int> fold(labels.rows, 0);
  std::vector<int> classes;
  for (int i = 0; i < labels.rows; ++i) classes.push_back(labels.at<int>(i));
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  for (int cls : classes) {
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

std::vector<std::vector<ReducedFold>> reduce_folds(const cv::Mat& features, const std::vector<int>& fold, int k,
                                                   const std::vector<double>& retained_variances) {
  std::vector<std::vector<ReducedFold>> out(retained_variances.size(), std::vector<ReducedFold>(k));
  tbb::parallel_for(0, k, [&](int f) {
    std::vector<int> tr, va;
    for (int i = 0; i < features.rows; ++i) (fold[i] == f ? va : tr).push_back(i);
    cv::Mat Xtr(static_cast<int>(tr.size()), features.cols, CV_32F), Xva(static_cast<int>(va.size()), features.cols, CV_32F);
    for (std::size_t i = 0; i < tr.size(); ++i) features.row(tr[i]).copyTo(Xtr.row(static_cast<int>(i)));
    for (std::size_t i = 0; i < va.size(); ++i) features.row(va[i]).copyTo(Xva.row(static_cast<int>(i)));
    // Normalization and PCA see the training folds only; one PCA serves every retained variance.
    bool any_pca = false;
    for (double r : retained_variances) any_pca = any_pca || r < 1.0;
    const FeatureReduction full = any_pca ? FeatureReduction::fit_all_components(Xtr) : FeatureReduction::fit(Xtr, 1.0);
    // Each retained variance keeps the leading components: project once onto all of them, then
    // take the leading columns.
    cv::Mat all_train, all_validation;
    for (std::size_t p = 0; p < retained_variances.size(); ++p) {
      const FeatureReduction r = full.truncated(retained_variances[p]);
      ReducedFold& rf = out[p][f];
      if (r.uses_pca()) {
        if (all_train.empty()) all_train = full.apply(Xtr), all_validation = full.apply(Xva);
        rf.train = all_train.colRange(0, r.output_dim()).clone();
        rf.validation = all_validation.colRange(0, r.output_dim()).clone();
      } else {
        rf.train = r.apply(Xtr);
        rf.validation = r.apply(Xva);
      }
      rf.train_index = tr;
      rf.validation_index = va;
    }
  });
  return out;
}

CvResult cross_validate(const std::vector<ReducedFold>& folds, const cv::Mat& labels, const ClassifierSpec& spec,
                        std::uint64_t seed) {
  CvResult out;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    const ReducedFold& rf = folds[f];
    if (rf.train_index.size() < 2 || rf.validation_index.empty()) continue;
    cv::Mat ytr(static_cast<int>(rf.train_index.size()), 1, CV_32S), yva(static_cast<int>(rf.validation_index.size()), 1, CV_32S);
    for (std::size_t i = 0; i < rf.train_index.size(); ++i) ytr.at<int>(static_cast<int>(i)) = labels.at<int>(rf.train_index[i]);
    for (std::size_t i = 0; i < rf.validation_index.size(); ++i) yva.at<int>(static_cast<int>(i)) = labels.at<int>(rf.validation_index[i]);
    const BinaryClassifier clf = BinaryClassifier::train(spec, rf.train, ytr, seed + static_cast<std::uint64_t>(f));
    const cv::Mat ptr = clf.predict(rf.train), pva = clf.predict(rf.validation);
    FoldResult r;
    r.model_bytes = clf.memory_bytes();
    r.dims = rf.train.cols;
    for (int i = 0; i < ytr.rows; ++i) r.train.add(ytr.at<int>(i) == 1, ptr.at<int>(i) == 1);
    for (int i = 0; i < yva.rows; ++i) {
      r.validation.add(yva.at<int>(i) == 1, pva.at<int>(i) == 1);
      if (yva.at<int>(i) != pva.at<int>(i)) r.misclassified.push_back(rf.validation_index[i]);
    }
    r.train_metrics = compute_metrics(r.train);
    r.validation_metrics = compute_metrics(r.validation);
    out.any_single_class = out.any_single_class || r.validation_metrics.single_class;
    out.misclassified.insert(out.misclassified.end(), r.misclassified.begin(), r.misclassified.end());
    out.folds.push_back(std::move(r));
  }
  std::sort(out.misclassified.begin(), out.misclassified.end());
  const double n = static_cast<double>(out.folds.size());
  for (double Metrics::*field : {&Metrics::ppv, &Metrics::tpr, &Metrics::acc, &Metrics::f1, &Metrics::f05}) {
    double s = 0, s2 = 0;
    for (const auto& f : out.folds) {
      s += f.validation_metrics.*field;
      s2 += (f.validation_metrics.*field) * (f.validation_metrics.*field);
    }
    const double mean = n ? s / n : 0.0;
    out.mean.*field = mean;
    out.stddev.*field = n > 1 ? std::sqrt(std::max(0.0, (s2 - n * mean * mean) / (n - 1))) : 0.0;
  }
  out.mean.single_class = out.any_single_class;
  if (!out.folds.empty()) {
    double bytes = 0, dims = 0;
    for (const auto& f : out.folds) bytes += static_cast<double>(f.model_bytes), dims += f.dims;
    out.model_bytes = static_cast<std::size_t>(bytes / n);
    out.dims = static_cast<int>(std::lround(dims / n));
  }
  return out;
}

CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, double retained_variance,
                        const ClassifierSpec& spec, int k, std::uint64_t seed) {
  const std::vector<int> fold = stratified_folds(labels, k, seed);
  return cross_validate(reduce_folds(features, fold, k, {retained_variance})[0], labels, spec, seed);
}

}  // namespace doorsim::ensemble
