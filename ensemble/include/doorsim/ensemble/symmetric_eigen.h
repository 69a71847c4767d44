#pragma once
// The leading eigenpairs of a symmetric matrix through LAPACK (OpenBLAS): Householder reduction to
// tridiagonal form (ssytrd), every eigenvalue of the tridiagonal (ssterf), then only the
// eigenvectors asked for (sstemr, MRRR) turned back into the matrix's coordinates (sormtr). On
// HOG's 8,100 × 8,100 covariance this replaces Eigen's full solver, which computes all 8,100
// eigenvectors for the 471 kept and took 4 of the default build's 7 minutes (session 13's profile,
// docs/PERFORMANCE.md). The result is exact to single precision, like Eigen's.
#include <Eigen/Core>
#include <functional>

namespace doorsim::ensemble {

struct SymmetricEigen {
  Eigen::VectorXf values;   // every eigenvalue, descending
  Eigen::MatrixXf vectors;  // n × k unit eigenvectors of values[0..k), each signed so its largest entry is positive
};

/// `a` is symmetric (its lower triangle is read) and is overwritten. `vectors_wanted` gets every
/// eigenvalue, descending, and returns how many leading eigenvectors to compute (0…n).
/// Throws std::invalid_argument for a matrix that is not square or not finite, and
/// std::runtime_error if LAPACK reports a failure.
SymmetricEigen symmetric_eigen(Eigen::MatrixXf& a, const std::function<int(const Eigen::VectorXf&)>& vectors_wanted);

}  // namespace doorsim::ensemble
