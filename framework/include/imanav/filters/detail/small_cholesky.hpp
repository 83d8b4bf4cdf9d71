#pragma once
// Cholesky factorisation A = L L^T of a small symmetric matrix, in place:
// the lower triangle becomes L, the strict upper triangle is zeroed (only
// the lower triangle of A is read). Eigen's LLT runs its blocked kernels
// (matrix-vector products on dynamic blocks) even for fixed sizes; for the
// filters' n <= 15 this plain loop takes under half the instructions
// (docs/performance.md). Returns false, with A partly overwritten, if A is
// not positive definite or not finite.
#include <Eigen/Core>
#include <cmath>

namespace imanav::filters::detail {

// Column J onwards of the factorisation for a compile-time size N: the
// entries below the diagonal of column J are updated together (a loop of
// compile-time length over contiguous memory, which vectorises), each with
// the same subtractions in the same order as the plain loop below.
template <int N, int J, class Mat>
bool choleskyColumnsFrom(Mat& A) {
  if constexpr (J < N) {
    double d = A(J, J);
    for (int k = 0; k < J; ++k) d -= A(J, k) * A(J, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    A(J, J) = ljj;
    constexpr int kLen = N - J - 1;
    if constexpr (kLen > 0) {
      double v[kLen];
      for (int i = 0; i < kLen; ++i) v[i] = A(J + 1 + i, J);
      for (int k = 0; k < J; ++k) {
        const double ajk = A(J, k);
        const double* col = &A.coeffRef(J + 1, k);
        for (int i = 0; i < kLen; ++i) v[i] -= col[i] * ajk;
      }
      for (int i = 0; i < kLen; ++i) A(J + 1 + i, J) = v[i] / ljj;
    }
    for (int i = 0; i < J; ++i) A(i, J) = 0.0;
    return choleskyColumnsFrom<N, J + 1>(A);
  }
  return true;
}

template <class Mat>
bool choleskyLowerInPlace(Mat& A) {
  constexpr int kN = Mat::RowsAtCompileTime;
  if constexpr (kN != Eigen::Dynamic) {
    return choleskyColumnsFrom<kN, 0>(A);
  } else {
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
}

}  // namespace imanav::filters::detail
