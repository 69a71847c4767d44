#include "doorsim/ensemble/pca_reduction.h"

#include "doorsim/ensemble/leading_components.h"
#include "doorsim/ensemble/symmetric_eigen.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <stdexcept>

namespace doorsim::ensemble {

int retained_components(const std::vector<double>& eigenvalues, double fraction) {
  const int n = static_cast<int>(eigenvalues.size());
  if (fraction >= 1.0 || n == 0) return n;
  const double total = std::accumulate(eigenvalues.begin(), eigenvalues.end(), 0.0);
  if (!(total > 0)) return std::min(n, 1);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    sum += eigenvalues[i];
    if (sum >= fraction * total * (1.0 - 1e-12)) return i + 1;
  }
  return n;
}

namespace {
// z-score per feature over the training rows; constant features keep scale 1 (and stay 0).
void fit_normalization(const cv::Mat& train, cv::Mat& mean_out, cv::Mat& inv_std_out) {
  mean_out.create(1, train.cols, CV_32F);
  inv_std_out.create(1, train.cols, CV_32F);
  cv::Mat mean, stddev;
  for (int j = 0; j < train.cols; ++j) {
    cv::meanStdDev(train.col(j), mean, stddev);
    const double s = stddev.at<double>(0);
    mean_out.at<float>(j) = static_cast<float>(mean.at<double>(0));
    inv_std_out.at<float>(j) = s > 1e-9 ? static_cast<float>(1.0 / s) : 1.0f;
  }
}

// The training rows z-scored by the normalization fitted on them (into mean_out, inv_std_out).
cv::Mat z_scored(const cv::Mat& train, cv::Mat& mean_out, cv::Mat& inv_std_out) {
  fit_normalization(train, mean_out, inv_std_out);
  cv::Mat z(train.size(), CV_32F);
  for (int i = 0; i < train.rows; ++i) z.row(i) = (train.row(i) - mean_out).mul(inv_std_out);
  return z;
}
}  // namespace

std::string to_string(PcaSolver solver) { return solver == PcaSolver::kLeading ? "leading" : "exact"; }

std::optional<PcaSolver> pca_solver_from_string(const std::string& name) {
  if (name == "exact") return PcaSolver::kExact;
  if (name == "leading") return PcaSolver::kLeading;
  return std::nullopt;
}

FeatureReduction FeatureReduction::fit_all_components(const cv::Mat& train) { return fit_components(train, 1.0); }

FeatureReduction FeatureReduction::fit_components(const cv::Mat& train, double max_retained_variance) {
  CV_Assert(train.type() == CV_32F && train.rows >= 2);
  FeatureReduction r;
  const cv::Mat z = z_scored(train, r.mean_, r.inv_std_);
  // The principal axes come from LAPACK's symmetric eigensolver (symmetric_eigen.h) on the smaller
  // of the two Gram matrices (D×D covariance, or N×N when there are fewer samples than features),
  // with only the eigenvectors the largest retained variance needs; cv::PCA holds and applies
  // them. Measured on 2,100 HOG vectors (8,100 values): cv::PCA's own fit 46 s, Eigen's solver
  // 5 s; on 10,744 (the default ensemble), Eigen's 3 min 44 s, this ~40 s (docs/PERFORMANCE.md).
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Z(
      z.ptr<float>(), z.rows, z.cols);
  const int n = z.rows, d = z.cols;
  // The first `count` eigenvalues as the variances truncated() counts: rounding's negatives as 0.
  const auto variances = [](const Eigen::VectorXf& descending, int count) {
    std::vector<double> v(descending.data(), descending.data() + count);
    for (double& x : v) x = std::max(0.0, x);
    return v;
  };
  const auto wanted = [&](const Eigen::VectorXf& descending, int with_variance) {
    if (max_retained_variance >= 1.0) return with_variance;
    return std::min(with_variance, std::max(1, retained_components(variances(descending, with_variance), max_retained_variance)));
  };
  Eigen::MatrixXf axes;  // columns: unit principal axes in feature space, by decreasing variance
  if (d <= n) {
    Eigen::MatrixXf C = (Z.transpose() * Z) / static_cast<float>(n);
    const SymmetricEigen es = symmetric_eigen(C, [&](const Eigen::VectorXf& v) { return wanted(v, d); });
    axes = es.vectors;
    r.spectrum_ = variances(es.values, d);
  } else {
    Eigen::MatrixXf G = (Z * Z.transpose()) / static_cast<float>(n);
    int with_variance = 0;  // the Gram matrix's rank: at most N − 1 after centring
    const SymmetricEigen es = symmetric_eigen(G, [&](const Eigen::VectorXf& lambda) {
      while (with_variance < lambda.size() && lambda[with_variance] > 1e-6f * std::max(lambda[0], 1e-30f)) ++with_variance;
      return wanted(lambda, with_variance);
    });
    axes = Z.transpose() * es.vectors;
    for (int i = 0; i < axes.cols(); ++i) axes.col(i).normalize();
    r.spectrum_ = variances(es.values, with_variance);
  }
  const int k = static_cast<int>(axes.cols());
  r.pca_.mean = cv::Mat::zeros(1, d, CV_32F);  // z is already centred
  r.pca_.eigenvectors.create(k, d, CV_32F);
  r.pca_.eigenvalues.create(k, 1, CV_32F);
  for (int i = 0; i < k; ++i) {
    r.pca_.eigenvalues.at<float>(i) = static_cast<float>(r.spectrum_[i]);
    for (int j = 0; j < d; ++j) r.pca_.eigenvectors.at<float>(i, j) = axes(j, i);
  }
  r.use_pca_ = true;
  return r;
}

FeatureReduction FeatureReduction::truncated(double retained_variance) const {
  FeatureReduction r = *this;
  r.retained_ = retained_variance;
  // 100% of the variance: with more features than training rows (HOG, PIX) that is the at most
  // N − 1 components the training rows span — lossless for them and 4–5× fewer values for the
  // classifiers; with fewer features (COV) it is the identity, so no PCA at all.
  // (Wide: the fit's spectrum, or the components of a reduction read from a file, are fewer than
  // the features.)
  const std::size_t features = static_cast<std::size_t>(pca_.eigenvectors.cols);
  const std::size_t rows = static_cast<std::size_t>(pca_.eigenvectors.rows);
  if (use_pca_ && retained_variance >= 1.0 && (spectrum_.empty() ? rows : spectrum_.size()) < features) {
    if (rows < spectrum_.size()) throw std::logic_error("FeatureReduction::truncated: fitted for less than 100% of the variance");
    return r;
  }
  if (retained_variance >= 1.0 || !use_pca_) {
    r.use_pca_ = false;
    r.pca_ = cv::PCA();
    r.spectrum_.clear();
    return r;
  }
  // The fraction is of the whole spectrum the fit saw (of the components kept, for a reduction
  // read from a file).
  std::vector<double> eig = spectrum_;
  if (eig.empty())
    for (int i = 0; i < pca_.eigenvalues.rows; ++i) eig.push_back(pca_.eigenvalues.at<float>(i));
  const int k = std::max(1, retained_components(eig, retained_variance));
  if (k > pca_.eigenvectors.rows) throw std::logic_error("FeatureReduction::truncated: fitted for a smaller retained variance");
  r.pca_.mean = pca_.mean;
  r.pca_.eigenvectors = pca_.eigenvectors.rowRange(0, k).clone();
  r.pca_.eigenvalues = pca_.eigenvalues.rowRange(0, k).clone();
  return r;
}

FeatureReduction FeatureReduction::fit(const cv::Mat& train, double retained_variance, PcaSolver solver) {
  CV_Assert(train.type() == CV_32F && train.rows >= 2);
  // Part of the variance of many features from many rows (HOG's 8,100 from 10,744 in the default
  // ensemble): only the leading axes, by subspace iteration, not every eigenvector of the full
  // covariance (4 of the build's 7 minutes, session 13). Smaller problems keep the exact solver.
  if (solver == PcaSolver::kLeading && retained_variance < 1.0 && std::min(train.rows, train.cols) > kExactEigenLimit) {
    FeatureReduction r;
    const LeadingComponents lc = leading_components(z_scored(train, r.mean_, r.inv_std_), retained_variance);
    r.pca_.mean = cv::Mat::zeros(1, train.cols, CV_32F);  // z is already centred
    r.pca_.eigenvectors = lc.axes;
    r.pca_.eigenvalues.create(lc.axes.rows, 1, CV_32F);
    for (int i = 0; i < lc.axes.rows; ++i) r.pca_.eigenvalues.at<float>(i) = static_cast<float>(lc.variances[i]);
    r.use_pca_ = true;
    r.retained_ = retained_variance;
    return r;
  }
  if (retained_variance < 1.0 || train.cols > train.rows) return fit_components(train, retained_variance).truncated(retained_variance);
  FeatureReduction r;
  fit_normalization(train, r.mean_, r.inv_std_);
  return r;
}

cv::Mat FeatureReduction::apply(const cv::Mat& rows) const {
  if (rows.cols != mean_.cols) throw std::invalid_argument("FeatureReduction: wrong feature length");
  cv::Mat z(rows.size(), CV_32F);
  for (int i = 0; i < rows.rows; ++i) {
    z.row(i) = (rows.row(i) - mean_).mul(inv_std_);
    if (use_pca_ && !pca_.mean.empty()) z.row(i) -= pca_.mean;  // zero for what fit writes
  }
  if (!use_pca_) return z;
  // The projection through Eigen, not cv::PCA::project: OpenCV's gemm goes to the system BLAS,
  // here the reference one, 10× slower on these sizes (docs/PERFORMANCE.md).
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const cv::Mat e = pca_.eigenvectors.isContinuous() ? pca_.eigenvectors : pca_.eigenvectors.clone();
  cv::Mat out(rows.rows, e.rows, CV_32F);
  Eigen::Map<RowMajor>(out.ptr<float>(), out.rows, out.cols).noalias() =
      Eigen::Map<const RowMajor>(z.ptr<float>(), z.rows, z.cols) * Eigen::Map<const RowMajor>(e.ptr<float>(), e.rows, e.cols).transpose();
  return out;
}

int FeatureReduction::output_dim() const { return use_pca_ ? pca_.eigenvectors.rows : mean_.cols; }

void FeatureReduction::write(cv::FileStorage& fs, const std::string& name) const {
  fs << name << "{";
  fs << "retained_variance" << retained_ << "use_pca" << static_cast<int>(use_pca_) << "mean" << mean_
     << "inv_std" << inv_std_;
  if (use_pca_) fs << "pca_mean" << pca_.mean << "pca_eigenvectors" << pca_.eigenvectors << "pca_eigenvalues" << pca_.eigenvalues;
  fs << "}";
}

FeatureReduction FeatureReduction::read(const cv::FileNode& node) {
  FeatureReduction r;
  node["retained_variance"] >> r.retained_;
  int use = 0;
  node["use_pca"] >> use;
  r.use_pca_ = use != 0;
  node["mean"] >> r.mean_;
  node["inv_std"] >> r.inv_std_;
  if (r.use_pca_) {
    node["pca_mean"] >> r.pca_.mean;
    node["pca_eigenvectors"] >> r.pca_.eigenvectors;
    node["pca_eigenvalues"] >> r.pca_.eigenvalues;
  }
  if (r.mean_.empty() || r.mean_.size() != r.inv_std_.size() ||
      (r.use_pca_ && r.pca_.eigenvectors.cols != r.mean_.cols)) {
    throw std::runtime_error("feature reduction block is incomplete or inconsistent");
  }
  return r;
}

}  // namespace doorsim::ensemble
