#pragma once
// filters::ProcessModel adapter of the navigation error model: 9 states,
// eqs. (2)-(3) discretised by Heun's method (eq. 6), the 6-state reduction
// of eqs. (24)-(25), or the 9 states with the sensor error states (15: biases,
// 21: biases and scale factors; nav/error_model.hpp). The nominal trajectory
// (start and end of the step) is set before every predict().
#include "imanav/filters/models.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::fusion {

class ErrorProcessModel final : public filters::ProcessModel {
 public:
  // dim: 9 (eq. 2), 6 (eq. 24), 15 or 21 (with sensor states of `sensors`).
  // Throws std::invalid_argument otherwise.
  explicit ErrorProcessModel(int dim, const nav::SensorStateModel& sensors = {});

  void setContext(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end);

  int dim() const override { return dim_; }
  void propagate(const filters::StateVector& x, double dt, filters::StateVector& out) const override;
  // All sigma points in one call, two per SSE2 lane pair (same values as propagate()).
  void propagatePoints(const filters::SigmaMatrix& X, double dt, filters::SigmaMatrix& Y) const override;
  bool jacobian(const filters::StateVector& x, double dt, filters::StateMatrix& F) const override;

  // Continuous Jacobian at X = 0 and the start context (for Q).
  filters::StateMatrix continuousJacobian() const;

 private:
  int dim_;
  nav::SensorStateModel sensors_;
  nav::ErrorModelContext start_;
  nav::ErrorModelContext end_;
};

// Context of the error model about a navigation state and the IMU sample
// that ends the step (calibration residuals zero: calibration applied).
nav::ErrorModelContext errorContext(const nav::NavState& nominal, const nav::ImuMeasurement& sample);

}  // namespace imanav::fusion
