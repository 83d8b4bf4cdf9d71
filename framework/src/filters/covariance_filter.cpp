#include "imanav/filters/detail/covariance_filter.hpp"

namespace imanav::filters::detail {

CovarianceFilter::CovarianceFilter(const CheckParams& checks) : checks_(checks) {}

FilterStatus CovarianceFilter::reset(const StateVector& x0, const StateMatrix& P0) {
  state_factor_current_ = false;
  FilterStatus s = checks_.stateAndCovariance(x0, P0);
  if (!s.ok()) return s;
  const int n = static_cast<int>(x0.size());
  s = configure(n);
  if (!s.ok()) return s;
  n_ = n;
  x_ = x0;
  P_ = P0;
  symmetrize(P_);
  nu_.resize(0);
  S_.resize(0, 0);
  return s;
}

FilterStatus CovarianceFilter::setState(const StateVector& x) {
  FilterStatus s = checks_.state(x, n_);
  if (s.ok()) x_ = x;
  return s;
}

FilterStatus CovarianceFilter::setState(const StateVector& x, const StateMatrix& P) {
  state_factor_current_ = false;
  FilterStatus s = checks_.state(x, n_);
  if (!s.ok()) return s;
  s = checks_.stateAndCovariance(x, P);
  if (!s.ok()) return s;
  x_ = x;
  P_ = P;
  symmetrize(P_);
  return s;
}

FilterStatus CovarianceFilter::commitPrediction() {
  const bool factor_ok = checks_.symmetricPositiveDefinite(P_new_);
  return commitFactored(factor_ok, checks_.stateLlt().matrixL(), false);
}

FilterStatus CovarianceFilter::commitUpdate() {
  const bool factor_ok = checks_.symmetricPositiveDefinite(P_new_);
  return commitFactored(factor_ok, checks_.stateLlt().matrixL(), true);
}

}  // namespace imanav::filters::detail
