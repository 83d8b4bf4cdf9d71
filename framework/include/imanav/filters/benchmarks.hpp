#pragma once
// Small reference models used by the conformance checks and the tests.
#include "imanav/filters/models.hpp"

namespace imanav::filters {

// 2-D constant velocity, state [px, py, vx, vy].
class ConstantVelocity2D : public ProcessModel {
 public:
  explicit ConstantVelocity2D(bool analytic_jacobian = true) : analytic_(analytic_jacobian) {}
  int dim() const override { return 4; }
  void propagate(const StateVector& x, double dt, StateVector& out) const override;
  bool jacobian(const StateVector& x, double dt, StateMatrix& F) const override;

  static StateMatrix transition(double dt);
  // Discretised continuous white acceleration of spectral density q per axis.
  static StateMatrix processNoise(double q, double dt);

 private:
  bool analytic_;
};

// Range and bearing of [px, py] seen from a sensor at (sx, sy):
// z = [sqrt(dx^2 + dy^2), atan2(dy, dx)]; the bearing residual is wrapped to (-pi, pi].
class RangeBearing : public MeasurementModel {
 public:
  explicit RangeBearing(double sx = 0.0, double sy = 0.0, bool analytic_jacobian = true)
      : sx_(sx), sy_(sy), analytic_(analytic_jacobian) {}
  int dim() const override { return 2; }
  int stateDim() const override { return 4; }
  void predict(const StateVector& x, MeasVector& z) const override;
  bool jacobian(const StateVector& x, MeasJacobian& H) const override;
  void residual(const MeasVector& z, const MeasVector& zhat, MeasVector& out) const override;

 private:
  double sx_, sy_;
  bool analytic_;
};

// Wrap an angle to (-pi, pi].
double wrapAngle(double a);

}  // namespace imanav::filters
