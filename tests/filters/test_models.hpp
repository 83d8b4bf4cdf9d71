#pragma once
// Smooth nonlinear test models of any size (no allocation in their calls).
#include <cmath>

#include "imanav/filters/models.hpp"

namespace filters_test {

using namespace imanav::filters;

// x_i <- x_i + dt * (0.1 sin(x_{i+1}) - 0.05 x_i), indices mod n.
class SmoothProcess : public ProcessModel {
 public:
  SmoothProcess(int n, bool analytic) : n_(n), analytic_(analytic) {}
  int dim() const override { return n_; }
  void propagate(const StateVector& x, double dt, StateVector& out) const override {
    out.resize(n_);
    for (int i = 0; i < n_; ++i) out(i) = x(i) + dt * (0.1 * std::sin(x((i + 1) % n_)) - 0.05 * x(i));
  }
  bool jacobian(const StateVector& x, double dt, StateMatrix& F) const override {
    if (!analytic_) return false;
    F.setIdentity(n_, n_);
    for (int i = 0; i < n_; ++i) {
      F(i, i) -= 0.05 * dt;
      F(i, (i + 1) % n_) += dt * 0.1 * std::cos(x((i + 1) % n_));
    }
    return true;
  }

 private:
  int n_;
  bool analytic_;
};

// z_i = x_i + 0.05 x_{i+1}^2 for i < m.
class SmoothMeasurement : public MeasurementModel {
 public:
  SmoothMeasurement(int m, int n, bool analytic) : m_(m), n_(n), analytic_(analytic) {}
  int dim() const override { return m_; }
  int stateDim() const override { return n_; }
  void predict(const StateVector& x, MeasVector& z) const override {
    z.resize(m_);
    for (int i = 0; i < m_; ++i) z(i) = x(i) + 0.05 * x((i + 1) % n_) * x((i + 1) % n_);
  }
  bool jacobian(const StateVector& x, MeasJacobian& H) const override {
    if (!analytic_) return false;
    H.setZero(m_, n_);
    for (int i = 0; i < m_; ++i) {
      H(i, i) += 1.0;
      H(i, (i + 1) % n_) += 0.1 * x((i + 1) % n_);
    }
    return true;
  }

 private:
  int m_, n_;
  bool analytic_;
};

}  // namespace filters_test
