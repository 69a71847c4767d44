#pragma once
// The thesis's binary classifiers (6.2.3–6.2.4, 8.1.2), through cv::ml: KNN (k = 3, 7, 11, 21),
// SVM linear and RBF (parameters searched on a bounded grid), AdaBoost discrete and real (tree
// depth 2 and 5) and random trees (max depth 3, 7, 19): 13 in all. Labels are 0/1 (one type
// against the rest).
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <optional>
#include <string>
#include <vector>

namespace doorsim::ensemble {

enum class ClassifierFamily { kKnn, kSvmLinear, kSvmRbf, kAdaDiscrete, kAdaReal, kRandomTrees };

struct ClassifierSpec {
  ClassifierFamily family = ClassifierFamily::kKnn;
  int parameter = 3;  ///< k for KNN, tree depth for AdaBoost and random trees, unused for SVMs
  /// SVMs only (not in the thesis): each class's C scaled by N / (2 · its rows), and the
  /// parameter search scored on the balanced error, so a type's few positives weigh as much as
  /// the thousands of rows against it. Named with "-BAL" (SVM-LIN-BAL, SVM-RBF-BAL).
  bool balanced = false;
  /// The thesis's abbreviation: KNN-3, SVM-LIN, SVM-RBF, ADA-DSC-2, ADA-REAL-5, RT-7 (and the
  /// balanced SVMs' SVM-LIN-BAL, SVM-RBF-BAL).
  std::string name() const;
};

/// The 13 classifiers of the thesis grid, in its table order.
const std::vector<ClassifierSpec>& thesis_classifiers();
/// A thesis classifier or a balanced SVM by name; nullopt for anything else.
std::optional<ClassifierSpec> classifier_from_name(const std::string& name);

/// A trained binary classifier. `samples` N×D CV_32F, `labels` N×1 CV_32S of 0/1.
class BinaryClassifier {
 public:
  /// `groups` (one id per row, or empty: each row its own): the SVMs' inner parameter folds keep
  /// whole groups (scene variants) on one side, like every other fold.
  static BinaryClassifier train(const ClassifierSpec& spec, const cv::Mat& samples, const cv::Mat& labels,
                                std::uint64_t seed, const std::vector<int>& groups = {});
  /// The same classifier as it is kept in a file: a linear SVM without the support vectors it
  /// was trained with (without_uncompressed_support_vectors); any other, itself. Cross-validation
  /// folds, which are never kept, skip it.
  BinaryClassifier for_storage() const;
  /// Predicted labels (N×1 CV_32S of 0/1): score > 0.
  cv::Mat predict(const cv::Mat& samples) const;
  /// Scores (N×1 CV_32F) in [−1, 1], positive for class 1; see classifier_scores.
  cv::Mat scores(const cv::Mat& samples) const;
  /// Bytes of the trained model's parameters in memory; see classifier_memory_bytes.
  std::size_t memory_bytes() const;
  const ClassifierSpec& spec() const { return spec_; }
  cv::Ptr<cv::ml::StatModel> model() const { return model_; }

 private:
  ClassifierSpec spec_;
  cv::Ptr<cv::ml::StatModel> model_;
  int training_rows_ = 0;
};

/// A trained linear SVM read back without the support vectors it was trained with: OpenCV keeps
/// them beside the one compressed vector it classifies with (w), and writes them too — 3,000–4,000
/// rows of 469 values for the default's HOG members, a third of its file. The same decision
/// function, bit for bit (the same w, ρ and α written and read exactly).
cv::Ptr<cv::ml::SVM> without_uncompressed_support_vectors(const cv::Ptr<cv::ml::SVM>& svm);

/// An untrained model of the family's cv::ml class, to read a saved one into.
cv::Ptr<cv::ml::StatModel> empty_classifier(ClassifierFamily family);

/// Continuous outputs of a trained binary model, in [−1, 1] and positive exactly when the model
/// predicts class 1: KNN 2·(share of the k neighbours voting 1) − 1; SVM tanh of the decision
/// value; AdaBoost tanh of the weighted vote sum (Real AdaBoost's sum is half the log-odds, so
/// this is 2p − 1); random trees 2·(share of trees voting 1) − 1. They are what the stacking MLP
/// sees, and what gives its reject margin something to measure.
cv::Mat classifier_scores(ClassifierFamily family, const cv::ml::StatModel& model, const cv::Mat& samples);
/// Bytes the model's parameters take in memory: stored samples (KNN), support vectors and
/// coefficients (SVM), tree nodes and splits (AdaBoost, random trees). For model selection by
/// footprint (thesis 8.3.4).
std::size_t classifier_memory_bytes(ClassifierFamily family, const cv::ml::StatModel& model, int training_rows);

}  // namespace doorsim::ensemble
