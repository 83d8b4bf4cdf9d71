#pragma once
// Extended Kalman filter: analytic Jacobians where the model provides them,
// central differences otherwise; Joseph-form covariance update.
#include "imanav/filters/detail/covariance_filter.hpp"

namespace imanav::filters {

struct EkfParams {
  // Central-difference step for coordinate j: h_j = numeric_step * max(1, |x_j|).
  // cbrt(machine epsilon) balances the O(h^2) truncation and O(eps/h) rounding
  // errors of a central difference (total error ~ eps^(2/3), about 4e-11).
  double numeric_step = 6.0554544523933395e-06;
  // Ignore the models' analytic Jacobians and always differentiate numerically
  // (to cross-check analytic Jacobians).
  bool numeric_jacobians = false;
  CheckParams checks;

  const char* validate() const;
};

class Ekf : public detail::CovarianceFilter {
 public:
  // Throws std::invalid_argument if params.validate() fails.
  explicit Ekf(const EkfParams& params = {});

  std::string_view name() const override { return "ekf"; }
  const EkfParams& params() const { return params_; }

  FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) override;
  FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                      const MeasMatrix& R) override;

 private:
  // F = df/dx at x_: analytic if available, else central differences.
  FilterStatus processJacobian(const ProcessModel& model, double dt);
  // H = dh/dx at x_: analytic if available, else central differences of residual().
  FilterStatus measurementJacobian(const MeasurementModel& model);

  EkfParams params_;
  Eigen::LLT<MeasMatrix> llt_s_;
  StateMatrix F_;
  StateMatrix A_;
  MeasJacobian H_;
  MeasJacobian KT_;
  GainMatrix PHt_;
  GainMatrix K_;
  GainMatrix KR_;
  StateMatrix AP_;
  StateVector xp_;
  StateVector fp_;
  StateVector fm_;
  MeasVector zp_;
  MeasVector zm_;
  MeasVector zhat_;
  MeasVector dz_;
};

}  // namespace imanav::filters
