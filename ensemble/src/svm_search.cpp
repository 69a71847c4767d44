#include "doorsim/ensemble/svm_search.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/ml.hpp>
#include <spdlog/spdlog.h>
#include <stdexcept>

#include "doorsim/ensemble/cross_validation.h"

namespace doorsim::ensemble {

cv::TermCriteria svm_termination() { return {cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4}; }

std::vector<double> svm_c_values(SvmKernel kernel) {
  if (kernel == SvmKernel::kLinear) return {0.01, 0.1, 1, 10, 100, 1000};
  return {0.1, 1, 10, 100, 1000};
}

std::vector<double> svm_gamma_values(SvmKernel kernel, int dims) {
  if (kernel == SvmKernel::kLinear) return {1.0};
  const double d = std::max(1, dims);
  return {0.1 / d, 1.0 / d, 10.0 / d};
}

cv::Mat balanced_class_weights(const cv::Mat& labels) {
  CV_Assert(labels.type() == CV_32S);
  int count[2] = {0, 0};
  for (int i = 0; i < labels.rows; ++i) count[labels.at<int>(i) != 0]++;
  cv::Mat w(2, 1, CV_64F);
  for (int c = 0; c < 2; ++c) w.at<double>(c) = count[c] ? labels.rows / (2.0 * count[c]) : 1.0;
  return w;
}

namespace {
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A kernel over row indices: each "sample" the SVM sees is one float holding its row number in
// the precomputed N×N kernel matrix.
class LookupKernel : public cv::ml::SVM::Kernel {
 public:
  explicit LookupKernel(const RowMajor& k) : k_(k) {}
  int getType() const override { return cv::ml::SVM::CUSTOM; }
  void calc(int vcount, int n, const float* vecs, const float* another, float* results) override {
    const float* row = k_.data() + static_cast<std::ptrdiff_t>(another[0]) * k_.cols();
    for (int i = 0; i < vcount; ++i) results[i] = row[static_cast<std::ptrdiff_t>(vecs[static_cast<std::ptrdiff_t>(i) * n])];
  }

 private:
  const RowMajor& k_;
};
}  // namespace

SvmParameters search_svm_parameters(SvmKernel kernel, const cv::Mat& samples, const cv::Mat& labels,
                                    const std::vector<double>& c_values, const std::vector<double>& gamma_values,
                                    int folds, std::uint64_t seed, const std::vector<int>& groups, bool balanced) {
  CV_Assert(samples.type() == CV_32F && labels.type() == CV_32S && samples.rows == labels.rows);
  if (c_values.empty() || gamma_values.empty() || folds < 2) throw std::invalid_argument("search_svm_parameters: empty grid");
  const int n = samples.rows;
  if (n > (1 << 24)) throw std::invalid_argument("search_svm_parameters: too many rows for float indices");
  const cv::Mat x = samples.isContinuous() ? samples : samples.clone();
  const Eigen::Map<const RowMajor> X(x.ptr<float>(), x.rows, x.cols);
  const RowMajor gram = X * X.transpose();
  RowMajor sq_dist;
  if (kernel == SvmKernel::kRbf) {
    const Eigen::VectorXf norm = gram.diagonal();
    sq_dist = ((-2.0f * gram).colwise() + norm).rowwise() + norm.transpose();
    sq_dist = sq_dist.cwiseMax(0.0f);
  }
  // Inner folds by scene variant too (a variant's near-copies on both sides would favour the
  // least regularized pair); too few groups for the folds: row by row.
  std::vector<int> distinct(groups);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const bool grouped = static_cast<int>(distinct.size()) >= folds && groups.size() == static_cast<std::size_t>(n);
  const std::vector<int> fold = grouped_stratified_folds(labels, grouped ? groups : std::vector<int>{}, folds, seed);
  std::vector<cv::Mat> idx_train(folds), y_train(folds), idx_held(folds), y_held(folds);
  for (int f = 0; f < folds; ++f) {
    for (int i = 0; i < n; ++i) {
      cv::Mat& idx = fold[i] == f ? idx_held[f] : idx_train[f];
      cv::Mat& y = fold[i] == f ? y_held[f] : y_train[f];
      idx.push_back(static_cast<float>(i));
      y.push_back(labels.at<int>(i));
    }
  }
  const cv::Mat weights = balanced_class_weights(labels);
  const double weight[2] = {balanced ? weights.at<double>(0) : 1.0, balanced ? weights.at<double>(1) : 1.0};
  SvmParameters best;
  best.errors = std::numeric_limits<int>::max();
  best.loss = std::numeric_limits<double>::infinity();
  RowMajor k_matrix;
  const auto lookup = cv::makePtr<LookupKernel>(kernel == SvmKernel::kRbf ? k_matrix : gram);
  for (double gamma : gamma_values) {
    if (kernel == SvmKernel::kRbf) k_matrix = (sq_dist * static_cast<float>(-gamma)).array().exp().matrix();
    for (double c : c_values) {
      int errors = 0;
      double loss = 0;
      for (int f = 0; f < folds; ++f) {
        if (idx_held[f].empty() || idx_train[f].empty()) continue;
        auto svm = cv::ml::SVM::create();
        svm->setType(cv::ml::SVM::C_SVC);
        svm->setCustomKernel(lookup);
        svm->setC(c);
        svm->setTermCriteria(svm_termination());
        if (balanced) svm->setClassWeights(weights);
        cv::Mat y_fold = y_train[f];
        double lo = 0, hi = 0;
        cv::minMaxLoc(y_fold, &lo, &hi);
        cv::Mat predicted;
        if (lo == hi) {
          predicted = cv::Mat(idx_held[f].rows, 1, CV_32F, cv::Scalar(lo));  // one class only: it predicts that
        } else {
          svm->train(cv::ml::TrainData::create(idx_train[f], cv::ml::ROW_SAMPLE, y_fold));
          svm->predict(idx_held[f], predicted);
        }
        for (int i = 0; i < predicted.rows; ++i) {
          const int truth = y_held[f].at<int>(i);
          if (std::lround(predicted.at<float>(i)) == truth) continue;
          errors++;
          loss += weight[truth != 0];
        }
      }
      spdlog::debug("svm search: C {} gamma {:.4g}: {} errors on {} inner folds of {} rows", c, gamma, errors, folds, n);
      // Grids ascend, so a strict improvement keeps the smaller C and γ on ties.
      if (loss < best.loss) best = {c, gamma, errors, loss};
    }
  }
  return best;
}

}  // namespace doorsim::ensemble
