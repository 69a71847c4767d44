#pragma once
// Stratified k-fold cross-validation of one configuration (feature reduction + classifier) on one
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

/// `features` N×D CV_32F (raw), `labels` N×1 CV_32S 0/1.
CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, double retained_variance,
                        const ClassifierSpec& spec, int k, std::uint64_t seed);

/// One fold's data, reduced with a reduction fitted on its training part only.
struct ReducedFold {
  cv::Mat train, validation;                     ///< reduced features
  std::vector<int> train_index, validation_index;  ///< rows of the full data set
};

/// Splits by `fold`, fits the reduction on each training part (all components once) and returns,
/// per retained variance, the reduced folds: what a grid shares between types and classifiers.
std::vector<std::vector<ReducedFold>> reduce_folds(const cv::Mat& features, const std::vector<int>& fold, int k,
                                                   const std::vector<double>& retained_variances);

/// Cross-validation of one classifier on prepared folds.
CvResult cross_validate(const std::vector<ReducedFold>& folds, const cv::Mat& labels, const ClassifierSpec& spec,
                        std::uint64_t seed);

}  // namespace doorsim::ensemble
