#include "imanav/filters/sigma_point_filter.hpp"

#include <type_traits>
#include <utility>

#include "imanav/filters/detail/small_cholesky.hpp"

namespace imanav::filters {
namespace {

// Types of one step for a state of compile-time size N: fixed-size for a
// fixed N, fixed-maximum-size for Eigen::Dynamic. Locals of these types live
// on the stack: a step allocates nothing.
template <int N>
struct StateShape {
  static constexpr int kMax = N == Eigen::Dynamic ? kMaxState : N;
  static constexpr int kMaxPoints = 2 * kMax + 1;
  using Vector = Eigen::Matrix<double, N, 1, 0, kMax, 1>;
  using Matrix = Eigen::Matrix<double, N, N, 0, kMax, kMax>;
  using Points = Eigen::Matrix<double, N, Eigen::Dynamic, 0, kMax, kMaxPoints>;
};

template <int N, int M>
struct MeasShape {
  static constexpr int kMax = M == Eigen::Dynamic ? kMaxMeas : M;
  using Vector = Eigen::Matrix<double, M, 1, 0, kMax, 1>;
  using Matrix = Eigen::Matrix<double, M, M, 0, kMax, kMax>;
  using Points = Eigen::Matrix<double, M, Eigen::Dynamic, 0, kMax, StateShape<N>::kMaxPoints>;
  using Gain = Eigen::Matrix<double, N, M, 0, StateShape<N>::kMax, kMax>;
  using GainT = Eigen::Matrix<double, M, N, 0, kMax, StateShape<N>::kMax>;
};

// Eqs. (9)/(13): column 0 = x (with a centre), then x +/- gamma L_j. Plain
// loops over the compact columns (rows known at compile time for a fixed
// state size).
template <class Vec, class Factor>
void drawPoints(const Vec& x, const Factor& L, const SigmaLayout& layout, SigmaMatrix& X) {
  constexpr int kRows = Vec::RowsAtCompileTime;
  const Eigen::Index n = kRows == Eigen::Dynamic ? x.size() : kRows;
  const Eigen::Index c = layout.center ? 1 : 0;
  const double g = layout.gamma;
  X.resize(n, 2 * n + c);
  double* out = X.data();  // column k at out + k * n
  if (c)
    for (Eigen::Index i = 0; i < n; ++i) out[i] = x(i);
  for (Eigen::Index j = 0; j < n; ++j) {
    double* plus = out + (c + j) * n;
    double* minus = out + (c + n + j) * n;
    for (Eigen::Index i = 0; i < n; ++i) {
      plus[i] = x(i) + g * L(i, j);
      minus[i] = x(i) - g * L(i, j);
    }
  }
}

// Index of the first column of a with a non-finite entry, -1 if none (one
// pass over the whole matrix first: the usual case).
template <class A>
int firstNonFiniteColumn(const A& a) {
  if (detail::allFiniteFast(a)) return -1;
  for (Eigen::Index k = 0; k < a.cols(); ++k)
    if (!a.col(k).allFinite()) return static_cast<int>(k);
  return 0;
}

// out = a b^T = sum_k a_k b_k^T over the columns k of a and b. One output
// column at a time, accumulated in a local array: with a fixed row count the
// compiler keeps it in registers and vectorises the row loop (Eigen
// vectorises none of the odd sizes 9 and 19, and sends 9 x 9 products to its
// blocked kernels).
template <class A, class B, class Out>
void productWithTranspose(const A& a, const B& b, Out& out) {
  constexpr int kRows = A::RowsAtCompileTime;
  constexpr int kMaxRows = A::MaxRowsAtCompileTime;
  const Eigen::Index rows = kRows == Eigen::Dynamic ? a.rows() : kRows;
  const Eigen::Index terms = a.cols();
  const double* pa = a.data();  // column-major, compact: column k at pa + k * rows
  out.resize(rows, b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    double acc[kMaxRows] = {};
    for (Eigen::Index k = 0; k < terms; ++k) {
      const double c = b(j, k);
      const double* col = pa + k * rows;
      for (Eigen::Index i = 0; i < rows; ++i) acc[i] += c * col[i];
    }
    for (Eigen::Index i = 0; i < rows; ++i) out(i, j) = acc[i];
  }
}

// out = L b^T for a lower-triangular L (R x R, R fixed): term k adds
// b(j, k) L_k only over the rows from k (rounded down to even, so that the
// compile-time row loops vectorise); the rows above hold exact zeros of L,
// so every entry is the same sum as in productWithTranspose().
template <int R, class B, class Out, int... K>
void lowerTimesTransposeTerms(const double* l, const B& b, Out& out, std::integer_sequence<int, K...>) {
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    double acc[R] = {};
    auto term = [&](auto k_constant) {
      constexpr int k = decltype(k_constant)::value;
      constexpr int start = k & ~1;
      const double c = b(j, k);
      const double* col = l + k * R;
      for (int i = start; i < R; ++i) acc[i] += c * col[i];
    };
    (term(std::integral_constant<int, K>{}), ...);
    for (int i = 0; i < R; ++i) out(i, j) = acc[i];
  }
}

template <class Factor, class B, class Out>
void lowerTimesTranspose(const Factor& L, const B& b, Out& out) {
  constexpr int kRows = Factor::RowsAtCompileTime;
  if constexpr (kRows != Eigen::Dynamic) {
    out.resize(kRows, b.rows());
    lowerTimesTransposeTerms<kRows>(L.data(), b, out, std::make_integer_sequence<int, kRows>{});
  } else {
    productWithTranspose(L, b, out);
  }
}

// The lower triangle of a b^T (R rows, R fixed) and its mirror, for a
// symmetric product: columns J, J + 1 together over the rows from J down, so
// every row loop has a compile-time length from an even start and
// vectorises (one entry above the diagonal per pair is computed and not
// used). Each lower entry is the same sum, in the same order, as in
// productWithTranspose().
template <int R, int J, class Out>
void symmetricProductColumns(const double* a, const double* b, Eigen::Index terms, Out& out) {
  if constexpr (J < R) {
    constexpr int kLen = R - J;
    constexpr bool kPair = J + 1 < R;
    double acc0[kLen] = {}, acc1[kLen] = {};
    for (Eigen::Index k = 0; k < terms; ++k) {
      const double* col = a + k * R + J;
      const double c0 = b[k * R + J];
      for (int i = 0; i < kLen; ++i) acc0[i] += c0 * col[i];
      if constexpr (kPair) {
        const double c1 = b[k * R + J + 1];
        for (int i = 0; i < kLen; ++i) acc1[i] += c1 * col[i];
      }
    }
    for (int i = 0; i < kLen; ++i) out(J + i, J) = out(J, J + i) = acc0[i];
    if constexpr (kPair)
      for (int i = 1; i < kLen; ++i) out(J + i, J + 1) = out(J + 1, J + i) = acc1[i];
    symmetricProductColumns<R, J + 2>(a, b, terms, out);
  }
}

// The sums of eqs. (12) and (16): sum_k w_k a_k a_k^T over the sigma points,
// the centre weight (if the layout has one) replaced by w0. Symmetric by
// construction for a fixed row count (the lower triangle mirrored).
template <class A, class Out>
void weightedOuterSum(const A& a, const SigmaLayout& layout, const SigmaWeights& w, double w0, Out& out) {
  typename A::PlainObject aw = a;
  for (Eigen::Index k = 0; k < aw.cols(); ++k) aw.col(k) *= (layout.center && k == 0) ? w0 : w(k);
  constexpr int kRows = A::RowsAtCompileTime;
  if constexpr (kRows != Eigen::Dynamic) {
    out.resize(kRows, kRows);
    symmetricProductColumns<kRows, 0>(a.data(), aw.data(), a.cols(), out);
  } else {
    productWithTranspose(a, aw, out);
  }
}

// Eq. (18): K = Pxz S^-1 with S = L L^T, as Y L^T = Pxz then K L = Y, one
// column at a time (vector operations on the columns; Eigen would send a
// matrix right-hand side to its blocked solver even for fixed sizes).
template <class Factor, class Gain>
void gainFromFactor(const Factor& L, Gain& K) {
  constexpr int kRows = Gain::RowsAtCompileTime;
  const Eigen::Index m = L.rows();
  const Eigen::Index rows = kRows == Eigen::Dynamic ? K.rows() : kRows;
  double* k = K.data();  // column-major, compact: column j at k + j * rows
  // Distinct columns of K: __restrict lets the compiler vectorise.
  auto axpy = [=](double f, const double* __restrict x, double* __restrict y) {
    for (Eigen::Index i = 0; i < rows; ++i) y[i] -= f * x[i];
  };
  auto scale = [=](double f, double* y) {
    for (Eigen::Index i = 0; i < rows; ++i) y[i] *= f;
  };
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index c = 0; c < j; ++c) axpy(L(j, c), k + c * rows, k + j * rows);
    scale(1.0 / L(j, j), k + j * rows);
  }
  for (Eigen::Index j = m - 1; j >= 0; --j) {
    for (Eigen::Index c = j + 1; c < m; ++c) axpy(L(c, j), k + c * rows, k + j * rows);
    scale(1.0 / L(j, j), k + j * rows);
  }
}

// Symmetrise P and factorise it into L; false if P is not finite or not
// positive definite.
template <class Matrix>
bool symmetricFactor(Matrix& P, Matrix& L) {
  if (!detail::allFiniteFast(P)) return false;
  detail::symmetrize(P);
  L = P;
  return detail::choleskyLowerInPlace(L);
}

FilterStatus badSigmaPoint(int k) {
  return FilterStatus::error(StatusCode::NumericalFailure, "process model returned a bad state for sigma point %d", k);
}

// |L^-1 nu|^2 (= nu^T S^-1 nu for S = L L^T, the NIS) by forward substitution.
template <class Factor, class Vec>
double squaredWhitened(const Factor& L, const Vec& nu) {
  const Eigen::Index m = nu.size();
  double w[kMaxMeas];
  double sum = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    double v = nu(i);
    for (Eigen::Index j = 0; j < i; ++j) v -= L(i, j) * w[j];
    w[i] = v / L(i, i);
    sum += w[i] * w[i];
  }
  return sum;
}

FilterStatus notPositiveDefiniteS() {
  return FilterStatus::error(StatusCode::NotPositiveDefinite, "innovation covariance S not positive definite");
}

FilterStatus badMeasuredPoint(int k) {
  return FilterStatus::error(StatusCode::NumericalFailure,
                             "measurement model returned a bad value for sigma point %d", k);
}

}  // namespace

SigmaPointFilter::SigmaPointFilter(const CheckParams& checks) : CovarianceFilter(checks) {}

template <class LowerFactor>
FilterStatus SigmaPointFilter::stateSquareRoot(LowerFactor& L) {
  if (stateFactorCurrent()) {
    L = stateFactor();
    return FilterStatus::success();
  }
  L = P_;  // lower-triangular square root (paper, below eq. 9)
  if (!detail::choleskyLowerInPlace(L))
    return FilterStatus::error(StatusCode::NumericalFailure, "Cholesky of P failed");
  return FilterStatus::success();
}

template <int N>
FilterStatus SigmaPointFilter::predictSized(const ProcessModel& model, const StateMatrix& Q, double dt) {
  using Shape = StateShape<N>;
  const int n = n_, p = points();
  typename Shape::Matrix L(n, n);
  FilterStatus s = stateSquareRoot(L);
  if (!s.ok()) return s;
  const typename Shape::Vector x = x_;
  SigmaMatrix X;
  drawPoints(x, L, layout_, X);  // eq. (9)

  SigmaMatrix propagated;
  model.propagatePoints(X, dt, propagated);  // eq. (10)
  if (propagated.rows() != n || propagated.cols() != p) return badSigmaPoint(0);
  if (const int bad = firstNonFiniteColumn(propagated); bad >= 0) return badSigmaPoint(bad);
  Eigen::Map<typename Shape::Points> Y(propagated.data(), n, p);

  typename Shape::Vector mean = Shape::Vector::Zero(n);  // eq. (11)
  for (int k = 0; k < p; ++k) mean += layout_.wm(k) * Y.col(k);
  Y.colwise() -= mean;
  typename Shape::Matrix P(n, n);
  weightedOuterSum(Y, layout_, layout_.wc, centreCovWeight(), P);  // eq. (12)
  P += Q;
  typename Shape::Matrix factor(n, n);
  bool factor_ok = symmetricFactor(P, factor);
  if (!factor_ok && layout_.psd_fallback && centreCovWeight() < 0.0) {
    weightedOuterSum(Y, layout_, layout_.wc, 0.0, P);
    P += Q;
    factor_ok = symmetricFactor(P, factor);
    ++fallbacks_;
  }
  return commitResult(factor_ok, mean, P, factor);
}

FilterStatus SigmaPointFilter::predict(const ProcessModel& model, const StateMatrix& Q, double dt) {
  FilterStatus s = checks_.process(model, Q, dt, n_);
  if (!s.ok()) return s;
  if (fixed_size_steps_) {
    switch (n_) {  // the GNSS/INS error states: 6, 9, 15, 21 (fusion/gnss_ins_filter.hpp)
      case 9: return predictSized<9>(model, Q, dt);
      case 6: return predictSized<6>(model, Q, dt);
      case 15: return predictSized<15>(model, Q, dt);
      case 21: return predictSized<21>(model, Q, dt);
      default: break;
    }
  }
  return predictSized<Eigen::Dynamic>(model, Q, dt);
}

template <int N, int M>
FilterStatus SigmaPointFilter::updateSized(const MeasurementModel& model, const MeasVector& z,
                                           const MeasMatrix& R) {
  using Shape = StateShape<N>;
  using Meas = MeasShape<N, M>;
  const int n = n_, m = model.dim();
  const typename Shape::Vector x = x_;
  typename Meas::Vector zhat(m);
  typename Meas::Matrix S(m, m), s_factor(m, m);
  typename Meas::Gain Pxz(n, m);
  // z = d .* x needs m = n: shapes that cannot have it skip the test.
  constexpr bool kSquare = N == M || N == Eigen::Dynamic || M == Eigen::Dynamic;
  MeasVector d;
  FilterStatus s;
  if constexpr (kSquare) {
    s = layout_.closed_form_linear && m == n && model.diagonalMap(d) && d.size() == n
            ? diagonalMoments<N, M>(d, R, zhat, S, s_factor, Pxz)
            : sigmaPointMoments<N, M>(model, R, zhat, S, s_factor, Pxz);
  } else {
    s = sigmaPointMoments<N, M>(model, R, zhat, S, s_factor, Pxz);
  }
  if (!s.ok()) return s;

  // Eq. (18).
  typename Meas::Gain K = Pxz;
  gainFromFactor(s_factor, K);

  // Eq. (19).
  model.residual(z, MeasVector(zhat), nu_new_);
  const typename Meas::Vector nu = nu_new_;
  const typename Shape::Vector x_updated = x + K.lazyProduct(nu);

  // Eq. (20): P - K S K^T, computed as P - K Pxz^T (K S = Pxz by eq. 18).
  typename Shape::Matrix KPxzT(n, n);  // = Pxz S^-1 Pxz^T: symmetric
  if constexpr (N != Eigen::Dynamic) {
    symmetricProductColumns<N, 0>(K.data(), Pxz.data(), m, KPxzT);
  } else {
    productWithTranspose(K, Pxz, KPxzT);
  }
  typename Shape::Matrix P = P_;
  P -= KPxzT;
  typename Shape::Matrix factor(n, n);
  const bool factor_ok = symmetricFactor(P, factor);
  s = commitResult(factor_ok, x_updated, P, factor, nu, S);
  if (s.ok()) nis_ = squaredWhitened(s_factor, nu);
  return s;
}

template <int N, int M, class Vec, class Mat, class Gain>
FilterStatus SigmaPointFilter::sigmaPointMoments(const MeasurementModel& model, const MeasMatrix& R, Vec& zhat_out,
                                                 Mat& S, Mat& s_factor, Gain& Pxz) {
  using Shape = StateShape<N>;
  using Meas = MeasShape<N, M>;
  const int n = n_, m = model.dim(), p = points();
  typename Shape::Matrix L(n, n);
  FilterStatus s = stateSquareRoot(L);
  if (!s.ok()) return s;
  const typename Shape::Vector x = x_;
  SigmaMatrix X;
  drawPoints(x, L, layout_, X);  // eq. (13): redrawn from the predicted covariance

  MeasSigmaMatrix zp, r;
  model.predictPoints(X, zp);  // eq. (14)
  if (zp.rows() != m || zp.cols() != p) return badMeasuredPoint(0);
  if (const int bad = firstNonFiniteColumn(zp); bad >= 0) return badMeasuredPoint(bad);

  // Eq. (15), written as Z_0 + sum W(m)_j r(Z_j, Z_0) (equal, as sum W(m) = 1)
  // so that a wrapping residual() handles angles.
  const MeasVector z0 = zp.col(0);
  model.residualPoints(zp, z0, r);
  MeasVector zhat = z0;
  for (int k = 1; k < p; ++k) zhat += layout_.wm(k) * r.col(k);
  model.residualPoints(zp, zhat, r);
  zhat_out = zhat;
  const Eigen::Map<const typename Meas::Points> Z(r.data(), m, p);  // deviations Z_k - zhat

  // Eq. (16): standard W(c) by default, the paper's W(m) on request.
  const SigmaWeights& ws = layout_.innovation_mean_weights ? layout_.wm : layout_.wc;
  const double ws0 = layout_.center ? ws(0) : 0.0;
  weightedOuterSum(Z, layout_, ws, ws0, S);
  S += R;
  bool s_ok = symmetricFactor(S, s_factor);
  if (!s_ok && layout_.psd_fallback && ws0 < 0.0) {
    weightedOuterSum(Z, layout_, ws, 0.0, S);
    S += R;
    s_ok = symmetricFactor(S, s_factor);
    ++fallbacks_;
  }
  if (!s_ok) return notPositiveDefiniteS();

  // Eq. (17) with the points paired: X_{c+j} - x = gamma L_j = -(X_{c+n+j} - x)
  // and the centre deviation is zero, so
  //   Pxz = sum_j gamma L_j (W_{c+j} dZ_{c+j} - W_{c+n+j} dZ_{c+n+j})^T = L E^T.
  const int c = layout_.center ? 1 : 0;
  typename Meas::GainT E(m, n);
  for (int j = 0; j < n; ++j)
    E.col(j) = layout_.gamma * (layout_.wc(c + j) * Z.col(c + j) - layout_.wc(c + n + j) * Z.col(c + n + j));
  lowerTimesTranspose(L, E, Pxz);
  return FilterStatus::success();
}

// Eqs. (14)-(17) for z = d .* x, in closed form. The points of eq. (13) are
// x and x +/- gamma L_j with paired weights W_j = 1 / (2 gamma^2), so for a
// linear h the unscented transform is exact: zhat = d .* x (the pairs
// cancel), Pzz = D P D + R and Pxz = P D, whichever weights eq. (16) uses
// (the centre deviation is zero). The sigma-point sums give the same to
// rounding (tests/filters/test_closed_form_update.cpp).
template <int N, int M, class Vec, class Mat, class Gain>
FilterStatus SigmaPointFilter::diagonalMoments(const MeasVector& d, const MeasMatrix& R, Vec& zhat, Mat& S,
                                               Mat& s_factor, Gain& Pxz) {
  const int n = n_;
  if (!detail::allFiniteFast(d)) return badMeasuredPoint(0);
  const typename StateShape<N>::Matrix P = P_;
  zhat = d.cwiseProduct(x_);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const double v = d(i) * P(i, j) * d(j) + R(i, j);
      S(i, j) = v;
      S(j, i) = v;
    }
    for (int i = 0; i < n; ++i) Pxz(i, j) = P(i, j) * d(j);
  }
  if (!symmetricFactor(S, s_factor)) return notPositiveDefiniteS();
  return FilterStatus::success();
}

template <int N>
FilterStatus SigmaPointFilter::updateForState(const MeasurementModel& model, const MeasVector& z,
                                              const MeasMatrix& R) {
  if constexpr (N != Eigen::Dynamic) {
    switch (model.dim()) {
      case 3: return updateSized<N, 3>(model, z, R);
      case 6: return updateSized<N, 6>(model, z, R);
      case 9: return updateSized<N, 9>(model, z, R);
      default: break;
    }
  }
  return updateSized<N, Eigen::Dynamic>(model, z, R);
}

FilterStatus SigmaPointFilter::update(const MeasurementModel& model, const MeasVector& z,
                                      const MeasMatrix& R) {
  FilterStatus s = checks_.measurement(model, z, R, n_);
  if (!s.ok()) return s;
  if (fixed_size_steps_) {
    switch (n_) {
      case 9: return updateForState<9>(model, z, R);
      case 6: return updateForState<6>(model, z, R);
      case 15: return updateForState<15>(model, z, R);
      case 21: return updateForState<21>(model, z, R);
      default: break;
    }
  }
  return updateSized<Eigen::Dynamic, Eigen::Dynamic>(model, z, R);
}

double SigmaPointFilter::lastNis() const { return nu_.size() == 0 ? 0.0 : nis_; }

}  // namespace imanav::filters
