// The PCA fit the ensemble build makes on HOG features: z-scoring, the covariance, its eigenpairs,
// keeping 75% of the variance. Three solvers on the same rows: LAPACK's (`exact`, the default
// since session 14: every eigenvalue, then only the eigenvectors kept), Eigen's full solver (the
// default before session 14; every eigenvector) and the subspace iteration (`pca_solver:
// leading`). Rows are synthetic with HOG's slowly falling spectrum; their size comes from
// DOORSIM_PCA_BENCH_FEATURES (default 2,100, above the size where `leading` takes over; the default ensemble's HOG has 8,100 features from
// 10,744 rows) with rows = 4/3 × features. Run:
//   DOORSIM_PCA_BENCH_FEATURES=4000 build/tests/bench/pca_bench
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <random>

#include "doorsim/ensemble/pca_reduction.h"

namespace {

using namespace doorsim::ensemble;
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

int features() {
  const char* env = std::getenv("DOORSIM_PCA_BENCH_FEATURES");
  const int d = env ? std::atoi(env) : 2100;
  return d > 10 ? d : 2100;
}

// rows × d values whose covariance has HOG's slowly falling spectrum (λ_i ∝ (i + 1)^-0.7) in random
// axes, as in tests/ensemble/leading_components_test.cpp.
const cv::Mat& rows() {
  static const cv::Mat m = [] {
    const int d = features(), n = d * 4 / 3;
    std::mt19937 rng(14);
    std::normal_distribution<float> g;
    Eigen::MatrixXf R(d, d);
    for (int i = 0; i < R.size(); ++i) R.data()[i] = g(rng);
    const Eigen::MatrixXf axes = Eigen::HouseholderQR<Eigen::MatrixXf>(R).householderQ();
    RowMajor Z(n, d);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < d; ++j) Z(i, j) = g(rng) * std::pow(static_cast<float>(j + 1), -0.35f);
    cv::Mat out(n, d, CV_32F);
    Eigen::Map<RowMajor>(out.ptr<float>(), n, d).noalias() = Z * axes.transpose();
    return out;
  }();
  return m;
}

void BM_PcaFitLapack(benchmark::State& state) {
  const cv::Mat& x = rows();  // made once, outside the timing
  int axes = 0;
  for (auto _ : state) benchmark::DoNotOptimize(axes = FeatureReduction::fit(x, 0.75).output_dim());
  state.counters["axes"] = axes;
}

void BM_PcaFitEigenFull(benchmark::State& state) {
  // Session 13's exact fit: the covariance of the z-scored rows, then every eigenpair by Eigen.
  const cv::Mat& x = rows();
  cv::Mat mean, stddev;
  for (auto _ : state) {
    cv::Mat z = x.clone();
    for (int j = 0; j < z.cols; ++j) {
      cv::meanStdDev(z.col(j), mean, stddev);
      z.col(j) = (z.col(j) - mean.at<double>(0)) / std::max(stddev.at<double>(0), 1e-9);
    }
    const Eigen::Map<const RowMajor> Z(z.ptr<float>(), z.rows, z.cols);
    const Eigen::MatrixXf C = (Z.transpose() * Z) / static_cast<float>(z.rows);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> es(C);
    benchmark::DoNotOptimize(es.eigenvalues().data());
  }
}

void BM_PcaFitLeading(benchmark::State& state) {
  const cv::Mat& x = rows();
  int axes = 0;
  for (auto _ : state) benchmark::DoNotOptimize(axes = FeatureReduction::fit(x, 0.75, PcaSolver::kLeading).output_dim());
  state.counters["axes"] = axes;
}

BENCHMARK(BM_PcaFitLapack)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PcaFitEigenFull)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PcaFitLeading)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
