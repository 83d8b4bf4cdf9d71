#include "imanav/filters/ekf.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace imanav::filters {

const char* EkfParams::validate() const {
  if (!(std::isfinite(numeric_step) && numeric_step > 0.0 && numeric_step < 1.0))
    return "numeric_step must be in (0, 1)";
  return checks.validate();
}

Ekf::Ekf(const EkfParams& params)
    : detail::CovarianceFilter(params.checks), params_(params), llt_s_(kMaxMeas) {
  const char* why = params_.validate();
  if (*why) throw std::invalid_argument(std::string("EkfParams: ") + why);
}

FilterStatus Ekf::processJacobian(const ProcessModel& model, double dt) {
  if (!params_.numeric_jacobians && model.jacobian(x_, dt, F_)) {
    if (F_.rows() != n_ || F_.cols() != n_ || !F_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure, "ekf: bad analytic F");
    return FilterStatus::success();
  }
  F_.resize(n_, n_);
  for (int j = 0; j < n_; ++j) {
    const double h = params_.numeric_step * std::max(1.0, std::abs(x_(j)));
    xp_ = x_;
    xp_(j) = x_(j) + h;
    model.propagate(xp_, dt, fp_);
    const double hi = xp_(j);
    xp_(j) = x_(j) - h;
    model.propagate(xp_, dt, fm_);
    if (fp_.size() != n_ || fm_.size() != n_)
      return FilterStatus::error(StatusCode::NumericalFailure, "ekf: process model output size");
    F_.col(j) = (fp_ - fm_) / (hi - xp_(j));
  }
  if (!F_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "ekf: numeric F not finite");
  return FilterStatus::success();
}

FilterStatus Ekf::measurementJacobian(const MeasurementModel& model) {
  const int m = model.dim();
  if (!params_.numeric_jacobians && model.jacobian(x_, H_)) {
    if (H_.rows() != m || H_.cols() != n_ || !H_.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure, "ekf: bad analytic H");
    return FilterStatus::success();
  }
  H_.resize(m, n_);
  for (int j = 0; j < n_; ++j) {
    const double h = params_.numeric_step * std::max(1.0, std::abs(x_(j)));
    xp_ = x_;
    xp_(j) = x_(j) + h;
    model.predict(xp_, zp_);
    const double hi = xp_(j);
    xp_(j) = x_(j) - h;
    model.predict(xp_, zm_);
    if (zp_.size() != m || zm_.size() != m)
      return FilterStatus::error(StatusCode::NumericalFailure,
                                 "ekf: measurement model output size");
    model.residual(zp_, zm_, dz_);
    H_.col(j) = dz_ / (hi - xp_(j));
  }
  if (!H_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "ekf: numeric H not finite");
  return FilterStatus::success();
}

FilterStatus Ekf::predict(const ProcessModel& model, const StateMatrix& Q, double dt) {
  FilterStatus s = checks_.process(model, Q, dt, n_);
  if (!s.ok()) return s;
  model.propagate(x_, dt, x_new_);
  if (x_new_.size() != n_)
    return FilterStatus::error(StatusCode::NumericalFailure, "ekf: process model output size");
  s = processJacobian(model, dt);
  if (!s.ok()) return s;
  AP_.noalias() = F_ * P_;
  P_new_.noalias() = AP_ * F_.transpose();
  P_new_ += Q;
  return commitPrediction();
}

FilterStatus Ekf::update(const MeasurementModel& model, const MeasVector& z, const MeasMatrix& R) {
  FilterStatus s = checks_.measurement(model, z, R, n_);
  if (!s.ok()) return s;
  const int m = model.dim();
  model.predict(x_, zhat_);
  if (zhat_.size() != m || !zhat_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "ekf: bad predicted measurement");
  s = measurementJacobian(model);
  if (!s.ok()) return s;

  PHt_.noalias() = P_ * H_.transpose();
  S_new_.noalias() = H_ * PHt_;
  S_new_ += R;
  detail::symmetrize(S_new_);
  llt_s_.compute(S_new_);
  if (llt_s_.info() != Eigen::Success)
    return FilterStatus::error(StatusCode::NotPositiveDefinite,
                               "ekf: innovation covariance S not positive definite");
  KT_ = llt_s_.solve(PHt_.transpose());  // S K^T = H P
  K_ = KT_.transpose();

  model.residual(z, zhat_, nu_new_);
  x_new_ = x_;
  x_new_.noalias() += K_ * nu_new_;

  // Joseph form: P = (I - K H) P (I - K H)^T + K R K^T.
  A_.setIdentity(n_, n_);
  A_.noalias() -= K_ * H_;
  AP_.noalias() = A_ * P_;
  P_new_.noalias() = AP_ * A_.transpose();
  KR_.noalias() = K_ * R;
  P_new_.noalias() += KR_ * K_.transpose();
  return commitUpdate();
}

}  // namespace imanav::filters
