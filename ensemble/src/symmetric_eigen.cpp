#include "doorsim/ensemble/symmetric_eigen.h"

#include <lapacke.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" void openblas_set_num_threads(int);

namespace doorsim::ensemble {
namespace {

void check(lapack_int info, const char* routine) {
  if (info != 0) throw std::runtime_error(std::string("symmetric_eigen: LAPACK ") + routine + " failed, info " + std::to_string(info));
}

// OpenBLAS on one thread, for the whole process and from its start (OpenCV's gemm goes through
// it too): the sums' order, and so every bit of a result, then does not depend on the machine's
// core count, and BLAS does not compete with the TBB workers that train the members. Set once:
// changing it while another thread is inside a call would make that call's result depend on timing.
void one_blas_thread() {
  static std::once_flag once;
  std::call_once(once, [] { openblas_set_num_threads(1); });
}
[[maybe_unused]] const bool kOneBlasThreadAtStart = (one_blas_thread(), true);

}  // namespace

SymmetricEigen symmetric_eigen(Eigen::MatrixXf& a, const std::function<int(const Eigen::VectorXf&)>& vectors_wanted) {
  if (a.rows() != a.cols()) throw std::invalid_argument("symmetric_eigen: the matrix is not square");
  if (!a.allFinite()) throw std::invalid_argument("symmetric_eigen: the matrix has a value that is not finite");
  const lapack_int n = static_cast<lapack_int>(a.rows());
  SymmetricEigen out;
  if (n == 0) return out;
  one_blas_thread();
  std::vector<float> diagonal(n), off_diagonal(n), tau(std::max<lapack_int>(1, n - 1));
  check(LAPACKE_ssytrd(LAPACK_COL_MAJOR, 'L', n, a.data(), n, diagonal.data(), off_diagonal.data(), tau.data()), "ssytrd");

  std::vector<float> ascending(diagonal), e(off_diagonal);
  check(LAPACKE_ssterf(n, ascending.data(), e.data()), "ssterf");
  out.values = Eigen::Map<const Eigen::VectorXf>(ascending.data(), n).reverse();
  const lapack_int k = std::clamp<lapack_int>(vectors_wanted(out.values), 0, n);
  out.vectors.resize(n, k);
  if (k == 0) return out;

  // The k largest of the tridiagonal's eigenpairs (sstemr counts from the smallest, 1-based). The
  // values stay ssterf's, the ones `vectors_wanted` counted.
  std::vector<float> d(diagonal), off(off_diagonal), w(n);
  std::vector<lapack_int> support(2 * static_cast<std::size_t>(k));
  Eigen::MatrixXf z(n, k);
  lapack_int found = 0;
  lapack_logical tryrac = 1;
  check(LAPACKE_sstemr(LAPACK_COL_MAJOR, 'V', 'I', n, d.data(), off.data(), 0.0f, 0.0f, n - k + 1, n, &found, w.data(),
                       z.data(), n, k, support.data(), &tryrac),
        "sstemr");
  if (found != k) throw std::runtime_error("symmetric_eigen: sstemr found " + std::to_string(found) + " of " + std::to_string(k) + " eigenvectors");
  check(LAPACKE_sormtr(LAPACK_COL_MAJOR, 'L', 'L', 'N', n, k, a.data(), n, tau.data(), z.data(), n), "sormtr");
  for (lapack_int j = 0; j < k; ++j) {
    auto v = z.col(k - 1 - j);  // sstemr's are ascending
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    out.vectors.col(j) = v(largest) < 0 ? Eigen::VectorXf(-v) : Eigen::VectorXf(v);
  }
  return out;
}

}  // namespace doorsim::ensemble
