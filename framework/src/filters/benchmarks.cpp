#include "imanav/filters/benchmarks.hpp"

#include <cmath>
#include <numbers>

namespace imanav::filters {

double wrapAngle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

StateMatrix ConstantVelocity2D::transition(double dt) {
  StateMatrix F = StateMatrix::Identity(4, 4);
  F(0, 2) = dt;
  F(1, 3) = dt;
  return F;
}

StateMatrix ConstantVelocity2D::processNoise(double q, double dt) {
  StateMatrix Q = StateMatrix::Zero(4, 4);
  const double a = q * dt * dt * dt / 3.0, b = q * dt * dt / 2.0, c = q * dt;
  for (int i = 0; i < 2; ++i) {
    Q(i, i) = a;
    Q(i, i + 2) = b;
    Q(i + 2, i) = b;
    Q(i + 2, i + 2) = c;
  }
  return Q;
}

void ConstantVelocity2D::propagate(const StateVector& x, double dt, StateVector& out) const {
  out.resize(4);
  out(0) = x(0) + dt * x(2);
  out(1) = x(1) + dt * x(3);
  out(2) = x(2);
  out(3) = x(3);
}

bool ConstantVelocity2D::jacobian(const StateVector&, double dt, StateMatrix& F) const {
  if (!analytic_) return false;
  F = transition(dt);
  return true;
}

void RangeBearing::predict(const StateVector& x, MeasVector& z) const {
  const double dx = x(0) - sx_, dy = x(1) - sy_;
  z.resize(2);
  z(0) = std::hypot(dx, dy);
  z(1) = std::atan2(dy, dx);
}

bool RangeBearing::jacobian(const StateVector& x, MeasJacobian& H) const {
  if (!analytic_) return false;
  const double dx = x(0) - sx_, dy = x(1) - sy_;
  const double r2 = dx * dx + dy * dy, r = std::sqrt(r2);
  H.setZero(2, 4);
  H(0, 0) = dx / r;
  H(0, 1) = dy / r;
  H(1, 0) = -dy / r2;
  H(1, 1) = dx / r2;
  return true;
}

void RangeBearing::residual(const MeasVector& z, const MeasVector& zhat, MeasVector& out) const {
  out = z - zhat;
  out(1) = wrapAngle(out(1));
}

}  // namespace imanav::filters
