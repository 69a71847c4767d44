#pragma once
// The SVMs' parameter search (the thesis used cv::ml::SVM::trainAuto): the (C, γ) pair with the
// fewest misclassified held-out rows over stratified inner folds of the training rows.
//
// trainAuto evaluates every kernel value from the feature vectors, for every pair and inner fold:
// at PCA-99/100 (1,300–2,100 values) that was 43% of the thesis grid. Every pair and inner fold
// uses the same kernel matrix up to γ, so this search computes the rows' Gram matrix once (one
// matrix product), and the SVMs it trains look their kernel values up in it (a cv::ml::SVM
// custom kernel over row indices). Only the final model, trained by the caller with the chosen
// pair and OpenCV's own kernel, touches the features again.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace doorsim::ensemble {

enum class SvmKernel { kLinear, kRbf };

struct SvmParameters {
  double c = 1.0;
  double gamma = 1.0;  ///< unused for the linear kernel
  int errors = 0;      ///< misclassified held-out rows over all inner folds, for the chosen pair
  /// What the search minimized: `errors`, or (balanced) each error weighted by its class's
  /// balanced_class_weights entry.
  double loss = 0;
};

/// Per class (labels 0/1) N / (2 · that class's rows): as cv::ml::SVM::setClassWeights takes them
/// (each class's C multiplied by its weight), a 2×1 CV_64F. A class with no rows weighs 1.
cv::Mat balanced_class_weights(const cv::Mat& labels);

/// The SMO solver's stopping rule, for the search's fits and the final model alike: 20,000
/// iterations, KKT tolerance 1e-4. Until session 12 the cap was 2,000, where the solver stopped
/// long before converging on the default dataset's 10,744 training rows (every linear C from 0.1
/// up gave the same held-out errors, and T0-HOG-75-SVM-LIN's inner folds counted 1,085–1,126
/// errors at the C chosen against 653–665 now). At 20,000 the linear fits at C = 0.01 match a
/// solver run to 10^6 iterations (665 against 667 errors); those at C ≥ 0.1 still stop at the cap,
/// so the search scores them as the final fit would be made: it compares procedures, not optima.
cv::TermCriteria svm_termination();

/// C values searched: 10^-2 … 10^3 (linear) or 10^-1 … 10^3 (RBF).
std::vector<double> svm_c_values(SvmKernel kernel);
/// γ values searched for `dims` features: 0.1/D, 1/D, 10/D. The features are z-scored (and rotated
/// by PCA), so the squared distance between two rows is about 2·D·(retained variance): γ near 1/D
/// is the kernel's natural scale. One value (1) for the linear kernel.
std::vector<double> svm_gamma_values(SvmKernel kernel, int dims);

/// `samples` N×D CV_32F, `labels` N×1 CV_32S of 0/1 with both classes present. Inner folds are
/// grouped and stratified (grouped_stratified_folds; `groups` empty or with fewer groups than
/// folds: each row its own group), deterministic from `seed`; ties go to the smaller γ, then the
/// smaller C (the smoother model). `balanced`: the fits weigh the classes by
/// balanced_class_weights, and the pair is chosen on the weighted errors (the balanced error).
SvmParameters search_svm_parameters(SvmKernel kernel, const cv::Mat& samples, const cv::Mat& labels,
                                    const std::vector<double>& c_values, const std::vector<double>& gamma_values,
                                    int folds, std::uint64_t seed, const std::vector<int>& groups = {},
                                    bool balanced = false);

}  // namespace doorsim::ensemble
