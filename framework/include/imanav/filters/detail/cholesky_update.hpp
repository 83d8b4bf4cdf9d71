#pragma once
// Rank-one update/downdate of a lower-triangular Cholesky factor, in place:
// L L^T <- L L^T + sign * v v^T (sign = +1 update, -1 downdate). v is used as
// workspace. Returns false (L then partly modified) if the result would not
// be positive definite; callers work on a copy and commit only on success.
#include <cmath>

namespace imanav::filters::detail {

template <class Mat, class Vec>
bool choleskyRankOne(Mat& L, Vec& v, double sign) {
  const auto n = L.rows();
  for (decltype(L.rows()) k = 0; k < n; ++k) {
    const double lkk = L(k, k);
    const double xk = v(k);
    const double r2 = lkk * lkk + sign * xk * xk;
    if (!(lkk > 0.0) || !(r2 > 0.0) || !std::isfinite(r2)) return false;
    const double r = std::sqrt(r2);
    const double c = r / lkk;
    const double s = xk / lkk;
    L(k, k) = r;
    for (decltype(L.rows()) i = k + 1; i < n; ++i) {
      L(i, k) = (L(i, k) + sign * s * v(i)) / c;
      v(i) = c * v(i) - s * L(i, k);
    }
  }
  return true;
}

}  // namespace imanav::filters::detail
