#include "doorsim/ensemble/cross_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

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

std::vector<int> grouped_stratified_folds(const std::vector<int>& labels, const std::vector<int>& groups, int k,
                                          std::uint64_t seed) {
  const std::size_t n = labels.size();
  if (!groups.empty() && groups.size() != n) throw std::invalid_argument("grouped folds: one group id per sample");
  if (k < 2) throw std::invalid_argument("grouped folds: k < 2");
  // Classes, dense.
  std::vector<int> classes(labels);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  const auto class_of = [&](int label) {
    return static_cast<int>(std::lower_bound(classes.begin(), classes.end(), label) - classes.begin());
  };
  const int c_count = static_cast<int>(classes.size());
  // Groups in order of first appearance, each with its rows and per-class counts.
  std::map<int, int> dense;
  std::vector<std::vector<int>> rows;
  for (std::size_t i = 0; i < n; ++i) {
    const int id = groups.empty() ? static_cast<int>(i) : groups[i];
    const auto it = dense.emplace(id, static_cast<int>(rows.size())).first;
    if (it->second == static_cast<int>(rows.size())) rows.emplace_back();
    rows[it->second].push_back(static_cast<int>(i));
  }
  const int g_count = static_cast<int>(rows.size());
  if (g_count < k) {
    throw std::invalid_argument("grouped folds: " + std::to_string(g_count) + " groups for " + std::to_string(k) +
                                " folds (a fold would be empty)");
  }
  std::vector<std::vector<int>> counts(g_count, std::vector<int>(c_count, 0));
  std::vector<double> total(c_count, 0.0);
  for (int g = 0; g < g_count; ++g)
    for (int i : rows[g]) counts[g][class_of(labels[i])]++, total[class_of(labels[i])] += 1.0;
  // Seeded random order (Fisher–Yates on the engine's raw output: std::shuffle's use of it is
  // unspecified), then largest first; the stable sort keeps the random order among equal sizes.
  std::vector<int> order(g_count);
  for (int g = 0; g < g_count; ++g) order[g] = g;
  std::mt19937_64 rng(seed * 2 + 0x9e3779b97f4a7c15ULL);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rows[a].size() > rows[b].size(); });
  std::vector<std::vector<double>> in_fold(k, std::vector<double>(c_count, 0.0));
  std::vector<std::size_t> fold_size(k, 0);
  std::vector<int> fold(n, 0);
  const double target = 1.0 / k;
  for (int g : order) {
    int best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int f = 0; f < k; ++f) {
      // Only fold f's shares change: the cost difference of adding g there.
      double cost = 0.0;
      for (int c = 0; c < c_count; ++c) {
        if (!counts[g][c]) continue;
        const double before = in_fold[f][c] / total[c] - target, after = (in_fold[f][c] + counts[g][c]) / total[c] - target;
        cost += after * after - before * before;
      }
      if (cost < best_cost - 1e-12 || (std::abs(cost - best_cost) <= 1e-12 && fold_size[f] < fold_size[best])) {
        best = f, best_cost = cost;
      }
    }
    for (int c = 0; c < c_count; ++c) in_fold[best][c] += counts[g][c];
    fold_size[best] += rows[g].size();
    for (int i : rows[g]) fold[i] = best;
  }
  return fold;
}

std::vector<int> grouped_stratified_folds(const cv::Mat& labels, const std::vector<int>& groups, int k,
                                          std::uint64_t seed) {
  std::vector<int> l(labels.rows);
  for (int i = 0; i < labels.rows; ++i) l[i] = labels.at<int>(i);
  return grouped_stratified_folds(l, groups, k, seed);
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
    // The components needed are those of the largest variance below 100%, or all of them when
    // 100% is asked with more features than rows (every component the rows span).
    bool any_pca = false;
    double needed = 0.0;
    for (double r : retained_variances) {
      any_pca = any_pca || r < 1.0;
      needed = std::max(needed, r < 1.0 || Xtr.cols > Xtr.rows ? std::min(r, 1.0) : 0.0);
    }
    const FeatureReduction full = any_pca ? FeatureReduction::fit_components(Xtr, needed) : FeatureReduction::fit(Xtr, 1.0);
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
                        std::uint64_t seed, const std::vector<int>& groups) {
  CvResult out;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    const ReducedFold& rf = folds[f];
    if (rf.train_index.size() < 2 || rf.validation_index.empty()) continue;
    cv::Mat ytr(static_cast<int>(rf.train_index.size()), 1, CV_32S), yva(static_cast<int>(rf.validation_index.size()), 1, CV_32S);
    for (std::size_t i = 0; i < rf.train_index.size(); ++i) ytr.at<int>(static_cast<int>(i)) = labels.at<int>(rf.train_index[i]);
    for (std::size_t i = 0; i < rf.validation_index.size(); ++i) yva.at<int>(static_cast<int>(i)) = labels.at<int>(rf.validation_index[i]);
    std::vector<int> gtr;
    if (!groups.empty())
      for (int i : rf.train_index) gtr.push_back(groups[i]);
    const BinaryClassifier clf = BinaryClassifier::train(spec, rf.train, ytr, seed + static_cast<std::uint64_t>(f), gtr);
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

CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, const std::vector<int>& groups,
                        double retained_variance, const ClassifierSpec& spec, int k, std::uint64_t seed) {
  const std::vector<int> fold = grouped_stratified_folds(labels, groups, k, seed);
  return cross_validate(reduce_folds(features, fold, k, {retained_variance})[0], labels, spec, seed, groups);
}

}  // namespace doorsim::ensemble
