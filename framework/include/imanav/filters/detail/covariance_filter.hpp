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
};

}  // namespace imanav::filters::detail
