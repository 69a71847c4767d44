#pragma once
// Stratified k-fold cross-validation of one configuration (feature reduction + classifier) on one
// one-vs-all problem, with everything fitted on the training folds only (thesis 7.2–7.3).
#include <cstdint>
#include <vector>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/metrics.h"

namespace doorsim::ensemble {

/// Fold of each sample (0 … k−1): each class is dealt round-robin over the folds after a seeded
/// shuffle, so every fold has the class balance of the whole.
std::vector<int> stratified_folds(const cv::Mat& labels, int k, std::uint64_t seed);

struct FoldResult {
  Confusion train, validation;
  Metrics train_metrics, validation_metrics;
  std::vector<int> misclassified;  ///< sample indices of validation errors
};

struct CvResult {
  std::vector<FoldResult> folds;
  Metrics mean, stddev;  ///< of the validation metrics across folds
  bool any_single_class = false;
  std::vector<int> misclassified;  ///< union over folds, sorted
};

/// `features` N×D CV_32F (raw), `labels` N×1 CV_32S 0/1.
CvResult cross_validate(const cv::Mat& features, const cv::Mat& labels, double retained_variance,
                        const ClassifierSpec& spec, int k, std::uint64_t seed);

}  // namespace doorsim::ensemble
