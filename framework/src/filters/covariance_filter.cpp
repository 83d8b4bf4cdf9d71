#include "imanav/filters/detail/covariance_filter.hpp"

namespace imanav::filters::detail {

CovarianceFilter::CovarianceFilter(const CheckParams& checks) : checks_(checks) {}

FilterStatus CovarianceFilter::reset(const StateVector& x0, const StateMatrix& P0) {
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
  if (!x_new_.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "%.*s: state not finite",
                               static_cast<int>(name().size()), name().data());
  if (!checks_.symmetricPositiveDefinite(P_new_))
    return FilterStatus::error(StatusCode::NumericalFailure,
                               "%.*s: covariance lost positive definiteness",
                               static_cast<int>(name().size()), name().data());
  x_ = x_new_;
  P_ = P_new_;
  return FilterStatus::success();
}

FilterStatus CovarianceFilter::commitUpdate() {
  FilterStatus s = commitPrediction();
  if (!s.ok()) return s;
  nu_ = nu_new_;
  S_ = S_new_;
  return s;
}

}  // namespace imanav::filters::detail
