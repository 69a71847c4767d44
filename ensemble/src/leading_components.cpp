#include "doorsim/ensemble/leading_components.h"

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <stdexcept>

namespace doorsim::ensemble {
namespace {

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRows = Eigen::Map<const RowMajor>;

constexpr int kColumnBlock = 128;  // the products' fixed column split (parallel, deterministic; each block repacks the rows)
constexpr int kPowerIterations = 5;

// out = a * b, column block by column block (the blocks are fixed, so is every sum's order).
template <typename A>
Eigen::MatrixXf product(const A& a, const Eigen::MatrixXf& b) {
  Eigen::MatrixXf out(a.rows(), b.cols());
  const int blocks = static_cast<int>((b.cols() + kColumnBlock - 1) / kColumnBlock);
  tbb::parallel_for(0, blocks, [&](int j) {
    const Eigen::Index first = static_cast<Eigen::Index>(j) * kColumnBlock;
    const Eigen::Index width = std::min<Eigen::Index>(kColumnBlock, b.cols() - first);
    out.middleCols(first, width).noalias() = a * b.middleCols(first, width);
  });
  return out;
}

Eigen::MatrixXf orthonormal_basis(const Eigen::MatrixXf& y) {
  const Eigen::HouseholderQR<Eigen::MatrixXf> qr(y);
  return qr.householderQ() * Eigen::MatrixXf::Identity(y.rows(), y.cols());
}

}  // namespace

LeadingComponents leading_components(const cv::Mat& centred, double fraction, std::uint64_t seed) {
  if (centred.type() != CV_32F || centred.rows < 2 || !centred.isContinuous()) {
    throw std::invalid_argument("leading_components: continuous CV_32F rows, at least two");
  }
  if (!(fraction > 0 && fraction < 1)) throw std::invalid_argument("leading_components: 0 < fraction < 1");
  const ConstRows Z(centred.ptr<float>(), centred.rows, centred.cols);
  const Eigen::Index n = Z.rows(), d = Z.cols(), rank_bound = std::min(n, d);
  LeadingComponents out;
  double sum_squares = 0;
  for (Eigen::Index i = 0; i < n; ++i) sum_squares += static_cast<double>(Z.row(i).squaredNorm());
  out.total_variance = sum_squares / static_cast<double>(n);
  if (!(out.total_variance > 0)) throw std::invalid_argument("leading_components: the rows have no variance");
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> gauss;
  Eigen::Index block = std::min<Eigen::Index>(rank_bound, 256);
  for (;;) {
    // A random start, then power iterations on the rows' covariance (ZᵀZ), orthonormalized each
    // time so the small directions are not lost to rounding.
    Eigen::MatrixXf start(d, block);
    for (Eigen::Index j = 0; j < block; ++j)
      for (Eigen::Index i = 0; i < d; ++i) start(i, j) = gauss(rng);
    Eigen::MatrixXf Q = orthonormal_basis(start);
    for (int it = 0; it < kPowerIterations; ++it) Q = orthonormal_basis(product(Z.transpose(), product(Z, Q)));
    // Rayleigh–Ritz: the covariance restricted to span(Q), solved exactly.
    const Eigen::MatrixXf W = product(Z, Q);  // n × block: the rows' coordinates in span(Q)
    const Eigen::MatrixXf B = (W.transpose() * W) / static_cast<float>(n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> es(B);
    const Eigen::VectorXf ritz = es.eigenvalues().reverse();
    const Eigen::MatrixXf V = es.eigenvectors().rowwise().reverse();
    double kept = 0;
    Eigen::Index k = 0;
    while (k < block && kept < fraction * out.total_variance) kept += std::max(0.0f, ritz[k++]);
    // The last axes of a block converge worst: keep an eighth of it as a margin, or widen it.
    const bool reached = kept >= fraction * out.total_variance;
    if ((reached && k <= block - block / 8) || block == rank_bound) {
      const Eigen::MatrixXf axes = Q * V.leftCols(k);  // d × k
      out.axes.create(static_cast<int>(k), static_cast<int>(d), CV_32F);
      Eigen::Map<RowMajor>(out.axes.ptr<float>(), k, d) = axes.transpose();
      for (Eigen::Index i = 0; i < k; ++i) out.variances.push_back(std::max(0.0f, ritz[i]));
      spdlog::debug("pca: {} axes of {} features hold {:.1f}% of the variance of {} rows (subspace of {})", k, d,
                    100.0 * kept / out.total_variance, n, block);
      return out;
    }
    // Too narrow: twice as wide while the fraction is out of reach, else a quarter wider than
    // the axes it took.
    block = std::min(rank_bound, reached ? k + k / 4 + 1 : 2 * block);
  }
}

}  // namespace doorsim::ensemble
