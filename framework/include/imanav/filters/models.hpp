#pragma once
// System models. A model is written once and runs under every filter: the
// sigma-point filters only call propagate()/predict(); the EKF also uses the
// optional analytic jacobian() and falls back to central differences.
#include <limits>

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
  // Y.col(k) = f(X.col(k), dt) for every column of X (the sigma points of
  // eq. 10), Y resized to dim() x X.cols(). The default calls propagate()
  // once per column; a model overrides it to share work between points, with
  // the same results. A column whose propagate() gave the wrong size comes
  // back as NaN (the filter reports that point). Must not allocate.
  virtual void propagatePoints(const SigmaMatrix& X, double dt, SigmaMatrix& Y) const {
    const int n = dim();
    Y.resize(n, X.cols());
    StateVector x, out;
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      x = X.col(k);
      propagate(x, dt, out);
      if (out.size() == n) {
        Y.col(k) = out;
      } else {
        Y.col(k).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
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
  // Z.col(k) = h(X.col(k)) for every column of X (eq. 14), Z resized to
  // dim() x X.cols(). The default calls predict() once per column; a column
  // whose predict() gave the wrong size comes back as NaN.
  virtual void predictPoints(const SigmaMatrix& X, MeasSigmaMatrix& Z) const {
    const int m = dim();
    Z.resize(m, X.cols());
    StateVector x;
    MeasVector z;
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      x = X.col(k);
      predict(x, z);
      if (z.size() == m) {
        Z.col(k) = z;
      } else {
        Z.col(k).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  // True if h(x) = d .* x exactly (m = n, residual() a plain difference),
  // with d written: the sigma-point filters then evaluate eqs. (14)-(17) in
  // closed form, which the unscented transform of a linear map equals
  // (zhat = d .* x, Pzz = D P D + R, Pxz = P D). Default: false.
  virtual bool diagonalMap(MeasVector& d) const { return false; }
  // out.col(k) = residual(Z.col(k), zref) for every column of Z. The default
  // calls residual() once per column; override both together.
  virtual void residualPoints(const MeasSigmaMatrix& Z, const MeasVector& zref, MeasSigmaMatrix& out) const {
    out.resize(Z.rows(), Z.cols());
    MeasVector z, r;
    for (Eigen::Index k = 0; k < Z.cols(); ++k) {
      z = Z.col(k);
      residual(z, zref, r);
      out.col(k) = r;
    }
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
  // A subclass that overrides residual() (to wrap angles) must return false.
  bool diagonalMap(MeasVector& d) const override {
    d = d_;
    return true;
  }
  void predictPoints(const SigmaMatrix& X, MeasSigmaMatrix& Z) const override {
    if (X.rows() != d_.size()) {  // a state of the wrong size: no value
      Z.setConstant(d_.size(), X.cols(), std::numeric_limits<double>::quiet_NaN());
      return;
    }
    const Eigen::Index m = d_.size();
    Z.resize(m, X.cols());
    const double* __restrict d = d_.data();
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      const double* __restrict x = X.data() + k * m;  // compact columns
      double* __restrict z = Z.data() + k * m;
      for (Eigen::Index i = 0; i < m; ++i) z[i] = d[i] * x[i];
    }
  }
  void residualPoints(const MeasSigmaMatrix& Z, const MeasVector& zref, MeasSigmaMatrix& out) const override {
    const Eigen::Index m = Z.rows();
    out.resize(m, Z.cols());
    const double* __restrict r = zref.data();
    for (Eigen::Index k = 0; k < Z.cols(); ++k) {
      const double* __restrict z = Z.data() + k * m;  // compact columns
      double* __restrict o = out.data() + k * m;
      for (Eigen::Index i = 0; i < m; ++i) o[i] = z[i] - r[i];
    }
  }

 private:
  MeasVector d_;
};

}  // namespace imanav::filters
