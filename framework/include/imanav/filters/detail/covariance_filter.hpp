#pragma once
// Shared bookkeeping of the filters that carry the full covariance P (EKF,
// UKF, CKF): storage, reset/setState, and check-before-commit. A derived
// filter computes its result into x_new_/P_new_ (and nu_new_/S_new_) and calls
// commit(); nothing touches x_/P_ unless the whole step succeeded.
#include "imanav/filters/detail/input_checks.hpp"
#include "imanav/filters/filter.hpp"

namespace imanav::filters::detail {

class CovarianceFilter : public Filter {
 public:
  FilterStatus reset(const StateVector& x0, const StateMatrix& P0) override;
  FilterStatus setState(const StateVector& x) override;
  FilterStatus setState(const StateVector& x, const StateMatrix& P) override;

  const StateVector& state() const override { return x_; }
  StateMatrix covariance() const override { return P_; }
  const MeasVector& lastInnovation() const override { return nu_; }
  const MeasMatrix& lastInnovationCovariance() const override { return S_; }

 protected:
  explicit CovarianceFilter(const CheckParams& checks);

  // Called by reset() with the new dimension before anything is committed;
  // a derived filter refuses dimensions its parameters cannot handle.
  virtual FilterStatus configure(int n) { return FilterStatus::success(); }

  // Symmetrise P_new_, require it positive definite, then x_ = x_new_, P_ = P_new_.
  FilterStatus commitPrediction();
  // As commitPrediction(), also storing nu_new_ and S_new_ as last innovation.
  FilterStatus commitUpdate();

  // As commitPrediction() (with_innovation false) or commitUpdate(), for a
  // P_new_ the caller has already symmetrised and factorised: factor_ok says
  // whether P_new_ is finite and positive definite, L is its lower Cholesky
  // factor. The factor is kept for the next step (stateFactor()).
  template <class Factor>
  FilterStatus commitFactored(bool factor_ok, const Factor& L, bool with_innovation);

  // As commitFactored(), for a result held in the caller's own (fixed-size)
  // storage: x, P and L go straight into x_, P_ and the kept factor (one
  // copy each instead of two); with an innovation nu and S, as commitUpdate().
  template <class Vec, class Mat, class Factor>
  FilterStatus commitResult(bool factor_ok, const Vec& x, const Mat& P, const Factor& L);
  template <class Vec, class Mat, class Factor, class MeasVec, class MeasMat>
  FilterStatus commitResult(bool factor_ok, const Vec& x, const Mat& P, const Factor& L, const MeasVec& nu,
                            const MeasMat& S);

  // The lower Cholesky factor of P_, valid while stateFactorCurrent(): set by
  // every commit, cleared by reset() and setState(x, P).
  bool stateFactorCurrent() const { return state_factor_current_; }
  const StateMatrix& stateFactor() const { return state_factor_; }

  int n_ = 0;
  StateVector x_;
  StateMatrix P_;
  MeasVector nu_;
  MeasMatrix S_;

  StateVector x_new_;
  StateMatrix P_new_;
  MeasVector nu_new_;
  MeasMatrix S_new_;

  InputChecks checks_;

 private:
  bool state_factor_current_ = false;
  StateMatrix state_factor_;
};

template <class Factor>
FilterStatus CovarianceFilter::commitFactored(bool factor_ok, const Factor& L, bool with_innovation) {
  return with_innovation ? commitResult(factor_ok, x_new_, P_new_, L, nu_new_, S_new_)
                         : commitResult(factor_ok, x_new_, P_new_, L);
}

template <class Vec, class Mat, class Factor>
FilterStatus CovarianceFilter::commitResult(bool factor_ok, const Vec& x, const Mat& P, const Factor& L) {
  state_factor_current_ = false;
  if (!x.allFinite())
    return FilterStatus::error(StatusCode::NumericalFailure, "%.*s: state not finite",
                               static_cast<int>(name().size()), name().data());
  if (!factor_ok)
    return FilterStatus::error(StatusCode::NumericalFailure,
                               "%.*s: covariance lost positive definiteness",
                               static_cast<int>(name().size()), name().data());
  x_ = x;
  P_ = P;
  state_factor_ = L;
  state_factor_current_ = true;
  return FilterStatus::success();
}

template <class Vec, class Mat, class Factor, class MeasVec, class MeasMat>
FilterStatus CovarianceFilter::commitResult(bool factor_ok, const Vec& x, const Mat& P, const Factor& L,
                                            const MeasVec& nu, const MeasMat& S) {
  FilterStatus s = commitResult(factor_ok, x, P, L);
  if (s.ok()) {
    nu_ = nu;
    S_ = S;
  }
  return s;
}

}  // namespace imanav::filters::detail
