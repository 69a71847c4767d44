#pragma once
// Grouped, stratified k-fold cross-validation of one configuration (feature reduction + classifier) on one
// one-vs-all problem, with everything fitted on the training folds only (thesis 7.2–7.3).
#include <cstdint>
#include <vector>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/metrics.h"

namespace doorsim::ensemble {

/// Fold of each sample (0 … k−1): each class (any non-negative labels: 0/1, or the three types)
/// is dealt round-robin over the folds after a seeded shuffle, so every fold has the class
/// balance of the whole.
std::vector<int> stratified_folds(const cv::Mat& labels, int k, std::uint64_t seed);

/// Fold of each sample (0 … k−1) with whole groups to folds: no group (views of one scene
/// variant, near-copies of each other) has samples on both sides of any fold. Still stratified
/// by class as far as the groups allow (StratifiedGroupKFold-like greedy): the groups in a seeded
/// random order, then largest first (a stable sort, so equal sizes keep the random order), each
/// to the fold that keeps every class's share of the folds closest to 1/k (the smallest sum over
/// classes of the squared deviations of the fold shares from 1/k after adding it); ties to the
/// fold with the fewest samples, then the lowest index. Deterministic from `seed`.
/// `groups`: one id per sample (any ints), or empty: each sample its own group. Throws
/// std::invalid_argument when there are fewer groups than folds (a fold would be empty).
std::vector<int> grouped_stratified_folds(const cv::Mat& labels, const std::vector<int>& groups, int k,
                                          std::uint64_t seed);
/// The same with labels as a vector.
std::vector<int> grouped_stratified_folds(const std::vector<int>& labels, const std::vector<int>& groups, int k,
                                          std::uint64_t seed);

struct FoldResult {
  Confusion train, validation;
  Metrics train_metrics, validation_metrics;
  std::vector<int> misclassified;  ///< sample indices of validation errors
  std::size_t model_bytes = 0;     ///< the fold's trained classifier in memory
  int dims = 0;                    ///< values per sample after the reduction
};

struct CvResult {
  std::vector<FoldResult> folds;
  Metrics mean, stddev;  ///< of the validation metrics across folds
  bool any_single_class = false;
  std::vector<int> misclassified;  ///< union over folds, sorted
  std::size_t model_bytes = 0;     ///< mean over folds
  int dims = 0;                    ///< mean over folds (rounded)
};

/// `features` N×D CV_32F (raw), `labels` N×1 CV_32S 0/1, `groups` one id per row (empty: each
/// row its own group); folds by grouped_stratified_folds.
CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, const std::vector<int>& groups,
                        double retained_variance, const ClassifierSpec& spec, int k, std::uint64_t seed);

/// One fold's data, reduced with a reduction fitted on its training part only.
struct ReducedFold {
  cv::Mat train, validation;                     ///< reduced features
  std::vector<int> train_index, validation_index;  ///< rows of the full data set
};

/// Splits by `fold`, fits the reduction on each training part (all components once) and returns,
/// per retained variance, the reduced folds: what a grid shares between types and classifiers.
std::vector<std::vector<ReducedFold>> reduce_folds(const cv::Mat& features, const std::vector<int>& fold, int k,
                                                   const std::vector<double>& retained_variances);

/// Cross-validation of one classifier on prepared folds; `groups` (per row of the full data set,
/// or empty) reach the classifier's own inner folds (the SVMs' parameter search).
CvResult cross_validate(const std::vector<ReducedFold>& folds, const cv::Mat& labels, const ClassifierSpec& spec,
                        std::uint64_t seed, const std::vector<int>& groups = {});

}  // namespace doorsim::ensemble
