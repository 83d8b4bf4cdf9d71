#include "imanav/filters/detail/sigma_point_filter.hpp"

namespace imanav::filters::detail {

SigmaPointFilter::SigmaPointFilter(const CheckParams& checks)
    : CovarianceFilter(checks), llt_p_(kMaxState), llt_s_(kMaxMeas) {}

FilterStatus SigmaPointFilter::drawSigmaPoints(const StateVector& x) {
  llt_p_.compute(P_);
  if (llt_p_.info() != Eigen::Success)
    return FilterStatus::error(StatusCode::NumericalFailure, "Cholesky of P failed");
  L_ = llt_p_.matrixL();  // lower-triangular square root (paper, below eq. 9)
  const int c = layout_.center ? 1 : 0;
  X_.resize(n_, points());
  if (c) X_.col(0) = x;
  for (int j = 0; j < n_; ++j) {
    X_.col(c + j) = x + layout_.gamma * L_.col(j);
    X_.col(c + n_ + j) = x - layout_.gamma * L_.col(j);
  }
  return FilterStatus::success();
}

FilterStatus SigmaPointFilter::propagatePoints(const ProcessModel& model, double dt) {
  Y_.resize(n_, points());
  for (int k = 0; k < points(); ++k) {
    xin_ = X_.col(k);
    model.propagate(xin_, dt, xout_);
    if (xout_.size() != n_ || !xout_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "process model returned a bad state for sigma point %d", k);
    Y_.col(k) = xout_;
  }
  return FilterStatus::success();
}

void SigmaPointFilter::predictedCovariance(const SigmaWeights& w, double w0, const StateMatrix& Q) {
  D_ = Y_.colwise() - x_new_;
  DW_ = D_ * w.asDiagonal();
  if (layout_.center) DW_.col(0) = w0 * D_.col(0);
  P_new_.noalias() = DW_ * D_.transpose();
  P_new_ += Q;
}

FilterStatus SigmaPointFilter::predict(const ProcessModel& model, const StateMatrix& Q, double dt) {
  FilterStatus s = checks_.process(model, Q, dt, n_);
  if (!s.ok()) return s;
  s = drawSigmaPoints(x_);  // eq. (9)
  if (!s.ok()) return s;
  s = propagatePoints(model, dt);  // eq. (10)
  if (!s.ok()) return s;
  x_new_.noalias() = Y_ * layout_.wm;  // eq. (11)
  predictedCovariance(layout_.wc, centreCovWeight(), Q);  // eq. (12)
  if (layout_.psd_fallback && centreCovWeight() < 0.0 &&
      !checks_.symmetricPositiveDefinite(P_new_)) {
    predictedCovariance(layout_.wc, 0.0, Q);
    ++fallbacks_;
  }
  return commitPrediction();
}

FilterStatus SigmaPointFilter::measurePoints(const MeasurementModel& model) {
  const int m = model.dim();
  Z_.resize(m, points());
  for (int k = 0; k < points(); ++k) {
    xin_ = X_.col(k);
    model.predict(xin_, zout_);
    if (zout_.size() != m || !zout_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "measurement model returned a bad value for sigma point %d", k);
    Z_.col(k) = zout_;
  }
  return FilterStatus::success();
}

void SigmaPointFilter::innovationCovariance(const SigmaWeights& w, double w0, const MeasMatrix& R) {
  DZW_ = DZ_ * w.asDiagonal();
  if (layout_.center) DZW_.col(0) = w0 * DZ_.col(0);
  S_new_.noalias() = DZW_ * DZ_.transpose();
  S_new_ += R;
  symmetrize(S_new_);
}

FilterStatus SigmaPointFilter::update(const MeasurementModel& model, const MeasVector& z,
                                      const MeasMatrix& R) {
  FilterStatus s = checks_.measurement(model, z, R, n_);
  if (!s.ok()) return s;
  s = drawSigmaPoints(x_);  // eq. (13): redrawn from the predicted covariance
  if (!s.ok()) return s;
  s = measurePoints(model);  // eq. (14)
  if (!s.ok()) return s;
  const int m = model.dim();

  // Eq. (15), written as Z_0 + sum W(m)_j r(Z_j, Z_0) (equal, as sum W(m) = 1)
  // so that a wrapping residual() handles angles.
  zref_ = Z_.col(0);
  zhat_ = zref_;
  for (int k = 1; k < points(); ++k) {
    zout_ = Z_.col(k);
    model.residual(zout_, zref_, r_);
    zhat_ += layout_.wm(k) * r_;
  }
  DZ_.resize(m, points());
  for (int k = 0; k < points(); ++k) {
    zout_ = Z_.col(k);
    model.residual(zout_, zhat_, r_);
    DZ_.col(k) = r_;
  }

  // Eq. (16): standard W(c) by default, the paper's W(m) on request.
  const SigmaWeights& ws = layout_.innovation_mean_weights ? layout_.wm : layout_.wc;
  const double ws0 = layout_.center ? ws(0) : 0.0;
  innovationCovariance(ws, ws0, R);
  llt_s_.compute(S_new_);
  if (llt_s_.info() != Eigen::Success && layout_.psd_fallback && ws0 < 0.0) {
    innovationCovariance(ws, 0.0, R);
    llt_s_.compute(S_new_);
    ++fallbacks_;
  }
  if (llt_s_.info() != Eigen::Success)
    return FilterStatus::error(StatusCode::NotPositiveDefinite,
                               "innovation covariance S not positive definite");

  // Eq. (17): the centre deviation is zero, so its weight does not matter.
  D_ = X_.colwise() - x_;
  DW_ = D_ * layout_.wc.asDiagonal();
  Pxz_.noalias() = DW_ * DZ_.transpose();

  // Eq. (18): K = Pxz S^-1, solved as S K^T = Pxz^T.
  KT_ = llt_s_.solve(Pxz_.transpose());
  K_ = KT_.transpose();

  // Eq. (19).
  model.residual(z, zhat_, nu_new_);
  x_new_ = x_;
  x_new_.noalias() += K_ * nu_new_;

  // Eq. (20).
  KS_.noalias() = K_ * S_new_;
  P_new_ = P_;
  P_new_.noalias() -= KS_ * K_.transpose();
  return commitUpdate();
}

}  // namespace imanav::filters::detail
