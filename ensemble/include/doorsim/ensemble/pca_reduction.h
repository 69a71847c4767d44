#pragma once
// Feature reduction, fitted on training rows only: z-score normalization per feature, then PCA
// (cv::PCA) keeping a fraction of the variance (thesis 6.2.2: 75%, 85%, 99%; 100% = no PCA).
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace doorsim::ensemble {

/// The number of leading components whose eigenvalues (descending) hold at least `fraction` of
/// their sum; all of them for fraction >= 1.
int retained_components(const std::vector<double>& eigenvalues, double fraction);

/// How a PCA below 100% finds its axes: every eigenvector of the covariance (exact), or only the
/// leading ones by subspace iteration (leading_components.h; much faster on HOG's 8,100 features,
/// the axes the same up to the iteration's accuracy).
enum class PcaSolver { kExact, kLeading };
/// "exact" / "leading", as configurations and ensemble files spell them.
std::string to_string(PcaSolver solver);
std::optional<PcaSolver> pca_solver_from_string(const std::string& name);

class FeatureReduction {
 public:
  /// With kLeading, above this many rows and features `fit` below 100% finds only the leading
  /// axes; at or below it, every eigenvector exactly whatever the solver.
  static constexpr int kExactEigenLimit = 2048;
  /// `train` is N×D CV_32F, one sample per row.
  static FeatureReduction fit(const cv::Mat& train, double retained_variance, PcaSolver solver = PcaSolver::kExact);
  /// Normalization and every principal component, to be truncated for several retained
  /// variances without fitting again (PCA dominates the training time).
  static FeatureReduction fit_all_components(const cv::Mat& train);
  /// The same, with only the components that hold `max_retained_variance` (all for 1.0): enough
  /// for truncated() at that variance or below, at a fraction of the cost on many features.
  static FeatureReduction fit_components(const cv::Mat& train, double max_retained_variance);
  /// A copy keeping the leading components that hold `retained_variance`. 1.0 keeps every
  /// component with variance: no PCA at all when there are at most as many features as training
  /// rows, otherwise the N − 1 or fewer components the rows span.
  FeatureReduction truncated(double retained_variance) const;
  /// Rows of D features → rows of output_dim() values (CV_32F).
  cv::Mat apply(const cv::Mat& rows) const;
  int input_dim() const { return mean_.cols; }
  int output_dim() const;
  /// False for the identity rotation (normalization only).
  bool uses_pca() const { return use_pca_; }
  double retained_variance() const { return retained_; }

  void write(cv::FileStorage& fs, const std::string& name) const;
  static FeatureReduction read(const cv::FileNode& node);

 private:
  cv::Mat mean_, inv_std_;  // 1×D CV_32F
  cv::PCA pca_;
  bool use_pca_ = false;
  double retained_ = 1.0;
  std::vector<double> spectrum_;  // every variance the fit found, descending (not stored in files)
};

}  // namespace doorsim::ensemble
