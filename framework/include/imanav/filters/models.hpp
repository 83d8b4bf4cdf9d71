#pragma once
// System models. A model is written once and runs under every filter: the
// sigma-point filters only call propagate()/predict(); the EKF also uses the
// optional analytic jacobian() and falls back to central differences.
#include "imanav/filters/types.hpp"

namespace imanav::filters {

// Discrete nonlinear process x_k = f(x_{k-1}, dt) + w, w ~ N(0, Q)  (paper eq. 6).
class ProcessModel {
 public:
  virtual ~ProcessModel() = default;
  // State dimension n the model expects.
  virtual int dim() const = 0;
  // out = f(x, dt). Must resize out to dim() and must not allocate.
  virtual void propagate(const StateVector& x, double dt, StateVector& out) const = 0;
  // F = df/dx at x. Returns false if the model provides no analytic Jacobian.
  virtual bool jacobian(const StateVector& x, double dt, StateMatrix& F) const { return false; }
};

// Measurement z = h(x) + v, v ~ N(0, R)  (paper eq. 7).
class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;
  // Measurement dimension m.
  virtual int dim() const = 0;
  // State dimension the model expects; 0 means "any" (not checked).
  virtual int stateDim() const { return 0; }
  // zhat = h(x). Must resize z to dim() and must not allocate.
  virtual void predict(const StateVector& x, MeasVector& z) const = 0;
  // H = dh/dx at x (m x n). Returns false if not provided.
  virtual bool jacobian(const StateVector& x, MeasJacobian& H) const { return false; }
  // out = z - zhat; override to wrap angles. Used for innovations, for
  // sigma-point deviations and for numeric Jacobians.
  virtual void residual(const MeasVector& z, const MeasVector& zhat, MeasVector& out) const {
    out = z - zhat;
  }
};

// x_k = F x_{k-1}. F is independent of dt (set it per step if it is not).
class LinearProcessModel : public ProcessModel {
 public:
  explicit LinearProcessModel(const StateMatrix& F) : F_(F) {}
  void setF(const StateMatrix& F) { F_ = F; }
  const StateMatrix& F() const { return F_; }

  int dim() const override { return static_cast<int>(F_.rows()); }
  void propagate(const StateVector& x, double, StateVector& out) const override {
    out.noalias() = F_ * x;
  }
  bool jacobian(const StateVector&, double, StateMatrix& F) const override {
    F = F_;
    return true;
  }

 private:
  StateMatrix F_;
};

// z = H x.
class LinearMeasurementModel : public MeasurementModel {
 public:
  explicit LinearMeasurementModel(const MeasJacobian& H) : H_(H) {}
  void setH(const MeasJacobian& H) { H_ = H; }
  const MeasJacobian& H() const { return H_; }

  int dim() const override { return static_cast<int>(H_.rows()); }
  int stateDim() const override { return static_cast<int>(H_.cols()); }
  void predict(const StateVector& x, MeasVector& z) const override { z.noalias() = H_ * x; }
  bool jacobian(const StateVector&, MeasJacobian& H) const override {
    H = H_;
    return true;
  }

 private:
  MeasJacobian H_;
};

// z = d .* x: a diagonal H with m = n (the local filters' eq. 7). The same
// values as LinearMeasurementModel with H = diag(d), at n multiplications per
// call instead of an n x n product (the sigma-point filters call it 2n + 1
// times per update).
class DiagonalMeasurementModel : public MeasurementModel {
 public:
  explicit DiagonalMeasurementModel(const MeasVector& d) : d_(d) {}
  void setDiagonal(const MeasVector& d) { d_ = d; }
  const MeasVector& diagonal() const { return d_; }

  int dim() const override { return static_cast<int>(d_.size()); }
  int stateDim() const override { return static_cast<int>(d_.size()); }
  void predict(const StateVector& x, MeasVector& z) const override { z = d_.cwiseProduct(x); }
  bool jacobian(const StateVector&, MeasJacobian& H) const override {
    H = d_.asDiagonal();
    return true;
  }

 private:
  MeasVector d_;
};

}  // namespace imanav::filters
