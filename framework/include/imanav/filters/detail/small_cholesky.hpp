#pragma once
// Cholesky factorisation A = L L^T of a small symmetric matrix, in place:
// the lower triangle becomes L, the strict upper triangle is zeroed (only
// the lower triangle of A is read). Eigen's LLT runs its blocked kernels
// (matrix-vector products on dynamic blocks) even for fixed sizes; for the
// filters' n <= 15 this plain loop takes under half the instructions
// (docs/performance.md). Returns false, with A partly overwritten, if A is
// not positive definite or not finite.
#include <cmath>

namespace imanav::filters::detail {

template <class Mat>
bool choleskyLowerInPlace(Mat& A) {
  using Index = decltype(A.rows());
  const Index n = A.rows();
  for (Index j = 0; j < n; ++j) {
    double d = A(j, j);
    for (Index k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    A(j, j) = ljj;
    for (Index i = j + 1; i < n; ++i) {
      double v = A(i, j);
      for (Index k = 0; k < j; ++k) v -= A(i, k) * A(j, k);
      A(i, j) = v / ljj;
    }
    for (Index i = 0; i < j; ++i) A(i, j) = 0.0;
  }
  return true;
}

}  // namespace imanav::filters::detail
