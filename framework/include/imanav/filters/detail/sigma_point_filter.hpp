#pragma once
// Additive-noise sigma-point Kalman filter: the algorithm of the paper's
// eqs. (9)-(20), parameterised by the sigma-point spread and weights. The UKF
// (2n+1 scaled points) and the CKF (2n cubature points) only choose those.
#include "imanav/filters/detail/covariance_filter.hpp"

namespace imanav::filters {

inline constexpr int kMaxSigma = 2 * kMaxState + 1;
using SigmaMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxState, kMaxSigma>;
using MeasSigmaMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeas, kMaxSigma>;
using SigmaWeights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSigma, 1>;

namespace detail {

// Point layout: with a centre, column 0 is x and columns 1..n / n+1..2n are
// x +/- gamma L_j; without, columns 0..n-1 / n..2n-1 are x +/- gamma L_j.
struct SigmaLayout {
  double gamma = 0.0;
  bool center = true;
  SigmaWeights wm;  // mean weights W(m)
  SigmaWeights wc;  // covariance weights W(c)
  // Weights of the eq.-(16) innovation covariance: wc (standard) or wm (as printed).
  bool innovation_mean_weights = false;
  // If a covariance with a negative centre weight is not positive definite,
  // recompute it with that weight set to 0 (PSD by construction).
  bool psd_fallback = true;
};

class SigmaPointFilter : public CovarianceFilter {
 public:
  FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) override;
  FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                      const MeasMatrix& R) override;

  // Number of covariances that needed the PSD fallback since construction.
  long fallbackCount() const { return fallbacks_; }
  const SigmaLayout& layout() const { return layout_; }

 protected:
  explicit SigmaPointFilter(const CheckParams& checks);
  SigmaLayout layout_;  // set by the derived configure()

 private:
  int points() const { return 2 * n_ + (layout_.center ? 1 : 0); }
  double centreCovWeight() const { return layout_.center ? layout_.wc(0) : 0.0; }
  // Eqs. (9)/(13): sigma points about x from the Cholesky factor of P_.
  FilterStatus drawSigmaPoints(const StateVector& x);
  // Eq. (10).
  FilterStatus propagatePoints(const ProcessModel& model, double dt);
  // Eq. (12) (weights w, centre weight replaced by w0): P_new_ = sum w D D^T + Q.
  void predictedCovariance(const SigmaWeights& w, double w0, const StateMatrix& Q);
  // Eq. (14).
  FilterStatus measurePoints(const MeasurementModel& model);
  // Eq. (16) with weights w and centre weight w0.
  void innovationCovariance(const SigmaWeights& w, double w0, const MeasMatrix& R);

  long fallbacks_ = 0;
  Eigen::LLT<StateMatrix> llt_p_;
  Eigen::LLT<MeasMatrix> llt_s_;
  StateMatrix L_;
  SigmaMatrix X_;   // sigma points
  SigmaMatrix Y_;   // propagated points f(X)
  SigmaMatrix D_;   // deviations from the mean
  SigmaMatrix DW_;  // weighted deviations
  MeasSigmaMatrix Z_;
  MeasSigmaMatrix DZ_;
  MeasSigmaMatrix DZW_;
  StateVector xin_;
  StateVector xout_;
  MeasVector zout_;
  MeasVector zref_;
  MeasVector r_;
  MeasVector zhat_;
  GainMatrix Pxz_;
  GainMatrix K_;
  MeasJacobian KT_;
  GainMatrix KS_;
};

}  // namespace detail
}  // namespace imanav::filters
