#include "imanav/filters/srukf.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "imanav/filters/detail/cholesky_update.hpp"
#include "imanav/filters/ukf.hpp"

namespace imanav::filters {

namespace {
UkfParams asUkf(const SrUkfParams& p) {
  UkfParams u;
  u.alpha = p.alpha;
  u.beta = p.beta;
  u.kappa = p.kappa;
  u.psd_fallback = p.psd_fallback;
  u.checks = p.checks;
  return u;
}
}  // namespace

const char* SrUkfParams::validate() const { return asUkf(*this).validate(); }

SrUkf::SrUkf(const SrUkfParams& params)
    : params_(params),
      checks_(params.checks),
      qr_state_(3 * kMaxState, kMaxState),
      qr_meas_(2 * kMaxState + kMaxMeas, kMaxMeas) {
  const char* why = params_.validate();
  if (*why) throw std::invalid_argument(std::string("SrUkfParams: ") + why);
}

StateMatrix SrUkf::covariance() const {
  StateMatrix P(n_, n_);
  P.noalias() = S_ * S_.transpose();
  return P;
}

FilterStatus SrUkf::adopt(const StateVector& x, const StateMatrix& P) {
  FilterStatus s = checks_.stateAndCovariance(x, P);
  if (!s.ok()) return s;
  x_ = x;
  S_ = checks_.stateLlt().matrixL();
  return s;
}

FilterStatus SrUkf::reset(const StateVector& x0, const StateMatrix& P0) {
  FilterStatus s = checks_.stateAndCovariance(x0, P0);
  if (!s.ok()) return s;
  const int n = static_cast<int>(x0.size());
  SigmaLayout layout;
  if (!Ukf::layoutFor(asUkf(params_), n, layout))
    return FilterStatus::error(StatusCode::NumericalFailure,
                               "srukf: n + kappa must be > 0 (n = %d)", n);
  layout_ = layout;
  n_ = n;
  x_ = x0;
  S_ = checks_.stateLlt().matrixL();
  nu_.resize(0);
  Sz_full_.resize(0, 0);
  return s;
}

FilterStatus SrUkf::setState(const StateVector& x) {
  FilterStatus s = checks_.state(x, n_);
  if (s.ok()) x_ = x;
  return s;
}

FilterStatus SrUkf::setState(const StateVector& x, const StateMatrix& P) {
  FilterStatus s = checks_.state(x, n_);
  if (!s.ok()) return s;
  return adopt(x, P);
}

void SrUkf::drawSigmaPoints(const StateVector& x) {
  X_.resize(n_, 2 * n_ + 1);
  X_.col(0) = x;
  for (int j = 0; j < n_; ++j) {
    X_.col(1 + j) = x + layout_.gamma * S_.col(j);
    X_.col(1 + n_ + j) = x - layout_.gamma * S_.col(j);
  }
}

template <class QR, class Out>
void SrUkf::lowerFactor(const QR& qr, int size, Out& out) {
  out = qr.matrixQR().topLeftCorner(size, size).template triangularView<Eigen::Upper>();
  out.transposeInPlace();
  for (int k = 0; k < size; ++k)
    if (out(k, k) < 0.0) out.col(k) = -out.col(k);
}

template <class Mat, class Vec>
bool SrUkf::centreTerm(Mat& L, Vec& v) {
  const double w0 = layout_.wc(0);
  if (w0 == 0.0) return true;
  v *= std::sqrt(std::abs(w0));
  if (w0 > 0.0) return detail::choleskyRankOne(L, v, 1.0);
  Mat backup = L;
  if (detail::choleskyRankOne(L, v, -1.0)) return true;
  if (!params_.psd_fallback) return false;
  L = backup;
  ++fallbacks_;
  return true;
}

FilterStatus SrUkf::predict(const ProcessModel& model, const StateMatrix& Q, double dt) {
  FilterStatus s = checks_.process(model, Q, dt, n_);
  if (!s.ok()) return s;
  checks_.processNoiseSqrt(G_);
  drawSigmaPoints(x_);  // eq. (9)
  const int N = 2 * n_ + 1;
  Y_.resize(n_, N);
  for (int k = 0; k < N; ++k) {  // eq. (10)
    xin_ = X_.col(k);
    model.propagate(xin_, dt, xout_);
    if (xout_.size() != n_ || !xout_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "srukf: process model returned a bad state for point %d", k);
    Y_.col(k) = xout_;
  }
  x_new_.noalias() = Y_ * layout_.wm;  // eq. (11)

  // Eq. (12) in square-root form: S = qr([sqrt(W1) (Y_1..2n - x), sqrt(Q)]^T),
  // then the rank-one term W0(c) (Y_0 - x)(Y_0 - x)^T.
  D_ = Y_.colwise() - x_new_;
  const double sw = std::sqrt(layout_.wc(1));
  A_.resize(3 * n_, n_);
  A_.topRows(2 * n_) = sw * D_.rightCols(2 * n_).transpose();
  A_.bottomRows(n_) = G_.transpose();
  qr_state_.compute(A_);
  lowerFactor(qr_state_, n_, S_new_);
  v_ = D_.col(0);
  if (!centreTerm(S_new_, v_) || !S_new_.allFinite() || !x_new_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "srukf: predicted factor failed");
  if (!(S_new_.diagonal().minCoeff() > 0.0))
    return FilterStatus::error(StatusCode::NumericalFailure, "srukf: predicted factor singular");
  x_ = x_new_;
  S_ = S_new_;
  return FilterStatus::success();
}

FilterStatus SrUkf::update(const MeasurementModel& model, const MeasVector& z,
                           const MeasMatrix& R) {
  FilterStatus s = checks_.measurement(model, z, R, n_);
  if (!s.ok()) return s;
  const int m = model.dim();
  const int N = 2 * n_ + 1;
  drawSigmaPoints(x_);  // eq. (13)
  Z_.resize(m, N);
  for (int k = 0; k < N; ++k) {  // eq. (14)
    xin_ = X_.col(k);
    model.predict(xin_, zout_);
    if (zout_.size() != m || !zout_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "srukf: measurement model returned a bad value for point %d", k);
    Z_.col(k) = zout_;
  }
  // Eq. (15) about Z_0 (see SigmaPointFilter::update).
  zref_ = Z_.col(0);
  zhat_ = zref_;
  for (int k = 1; k < N; ++k) {
    zin_ = Z_.col(k);
    model.residual(zin_, zref_, r_);
    zhat_ += layout_.wm(k) * r_;
  }
  DZ_.resize(m, N);
  for (int k = 0; k < N; ++k) {
    zin_ = Z_.col(k);
    model.residual(zin_, zhat_, r_);
    DZ_.col(k) = r_;
  }

  // Eq. (16) in square-root form, R = L_R L_R^T.
  const double sw = std::sqrt(layout_.wc(1));
  B_.resize(2 * n_ + m, m);
  B_.topRows(2 * n_) = sw * DZ_.rightCols(2 * n_).transpose();
  B_.bottomRows(m) = checks_.measLlt().matrixU();
  qr_meas_.compute(B_);
  lowerFactor(qr_meas_, m, Sz_);
  vz_ = DZ_.col(0);
  if (!centreTerm(Sz_, vz_) || !Sz_.allFinite() || !(Sz_.diagonal().minCoeff() > 0.0))
    return FilterStatus::error(StatusCode::NotPositiveDefinite,
                               "srukf: innovation covariance not positive definite");

  // Eq. (17); the centre deviation is zero.
  D_ = X_.colwise() - x_;
  Pxz_.noalias() = D_.rightCols(2 * n_) * DZ_.rightCols(2 * n_).transpose();
  Pxz_ *= layout_.wc(1);

  // Eq. (18): K = Pxz (Sz Sz^T)^-1 by two triangular solves.
  KT_ = Pxz_.transpose();
  Sz_.triangularView<Eigen::Lower>().solveInPlace(KT_);
  Sz_.transpose().triangularView<Eigen::Upper>().solveInPlace(KT_);
  K_ = KT_.transpose();

  // Eq. (19).
  model.residual(z, zhat_, nu_new_);
  x_new_ = x_;
  x_new_.noalias() += K_ * nu_new_;

  // Eq. (20) as m sequential downdates of S by the columns of U = K Sz.
  U_.noalias() = K_ * Sz_;
  S_new_ = S_;
  for (int j = 0; j < m; ++j) {
    v_ = U_.col(j);
    if (!detail::choleskyRankOne(S_new_, v_, -1.0))
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "srukf: covariance downdate lost positive definiteness");
  }
  if (!x_new_.allFinite() || !S_new_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "srukf: update not finite");
  x_ = x_new_;
  S_ = S_new_;
  nu_ = nu_new_;
  Sz_full_.noalias() = Sz_ * Sz_.transpose();
  return FilterStatus::success();
}

}  // namespace imanav::filters
