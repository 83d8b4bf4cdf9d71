#pragma once
// Additive-noise sigma-point Kalman filter: the algorithm of the paper's
// eqs. (9)-(20), parameterised by the sigma-point spread and weights. The UKF
// (2n+1 scaled points) and the CKF (2n cubature points) only choose those.
// The base of sigma-point filters of this kind: a derived filter sets
// layout_ in its configure(n).
#include "imanav/filters/detail/covariance_filter.hpp"

namespace imanav::filters {

using SigmaWeights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSigma, 1>;

// Point layout: with a centre, column 0 is x and columns 1..n / n+1..2n are
// x +/- gamma L_j; without, columns 0..n-1 / n..2n-1 are x +/- gamma L_j.
struct SigmaLayout {
  double gamma = 0.0;
  bool center = true;
  SigmaWeights wm;  // mean weights W(m)
  SigmaWeights wc;  // covariance weights W(c)
  // Weights of the eq.-(16) innovation covariance: wc (standard) or wm (as printed).
  bool innovation_mean_weights = false;
  // A measurement model that declares itself z = d .* x
  // (MeasurementModel::diagonalMap) gets eqs. (14)-(17) in closed form,
  // which its unscented transform equals; false always sums the points.
  bool closed_form_linear = true;
  // If a covariance with a negative centre weight is not positive definite,
  // recompute it with that weight set to 0 (PSD by construction).
  bool psd_fallback = true;
};

class SigmaPointFilter : public detail::CovarianceFilter {
 public:
  FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) override;
  FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                      const MeasMatrix& R) override;
  // Computed by the last update from its Cholesky factor of S.
  double lastNis() const override;

  // Number of covariances that needed the PSD fallback since construction.
  long fallbackCount() const { return fallbacks_; }
  const SigmaLayout& layout() const { return layout_; }

  // The steps run on fixed-size Eigen types for the state sizes 6 and 9 with
  // measurement sizes 3, 6 and 9 (the navigation filters' shapes), on
  // fixed-maximum-size types otherwise. Both are one implementation; false
  // forces the general one (for tests comparing the two).
  void setFixedSizeSteps(bool enabled) { fixed_size_steps_ = enabled; }

 protected:
  explicit SigmaPointFilter(const CheckParams& checks);
  SigmaLayout layout_;  // set by the derived configure()

 private:
  template <int N>
  FilterStatus predictSized(const ProcessModel& model, const StateMatrix& Q, double dt);
  template <int N, int M>
  FilterStatus updateSized(const MeasurementModel& model, const MeasVector& z, const MeasMatrix& R);
  // Eqs. (14)-(17): zhat, S = Pzz + R with its lower Cholesky factor, Pxz;
  // from the sigma points, or in closed form for z = d .* x.
  template <int N, int M, class Vec, class Mat, class Gain>
  FilterStatus sigmaPointMoments(const MeasurementModel& model, const MeasMatrix& R, Vec& zhat, Mat& S,
                                 Mat& s_factor, Gain& Pxz);
  template <int N, int M, class Vec, class Mat, class Gain>
  FilterStatus diagonalMoments(const MeasVector& d, const MeasMatrix& R, Vec& zhat, Mat& S, Mat& s_factor,
                               Gain& Pxz);
  template <int N>
  FilterStatus updateForState(const MeasurementModel& model, const MeasVector& z, const MeasMatrix& R);
  // Eqs. (9)/(13): the sigma points are drawn from chol(P_), which the last
  // commit has already computed (CovarianceFilter::stateFactorCurrent()).
  template <class LowerFactor>
  FilterStatus stateSquareRoot(LowerFactor& L);

  int points() const { return 2 * n_ + (layout_.center ? 1 : 0); }
  double centreCovWeight() const { return layout_.center ? layout_.wc(0) : 0.0; }

  long fallbacks_ = 0;
  bool fixed_size_steps_ = true;
  double nis_ = 0.0;  // of the last update, from the Cholesky factor of S
};

}  // namespace imanav::filters
