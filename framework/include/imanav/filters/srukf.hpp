#pragma once
// Square-root UKF (van der Merwe & Wan 2001) for long runs: propagates the
// lower-triangular factor S of P = S S^T with QR decompositions and Cholesky
// rank-one updates/downdates, so P stays symmetric positive semi-definite by
// construction. Same sigma points, weights and eq.-(13) redraw as Ukf; the
// innovation covariance always uses W(c).
#include <Eigen/QR>
#include <optional>

#include "imanav/filters/detail/input_checks.hpp"
#include "imanav/filters/filter.hpp"
#include "imanav/filters/sigma_point_filter.hpp"

namespace imanav::filters {

struct SrUkfParams {
  double alpha = 1.0;            // as UkfParams::alpha
  double beta = 2.0;             // as UkfParams::beta
  std::optional<double> kappa;   // unset: 3 - n
  // If the W0(c) < 0 downdate fails, drop that term (W0(c) = 0) instead of failing.
  bool psd_fallback = true;
  CheckParams checks;

  const char* validate() const;
};

class SrUkf : public Filter {
 public:
  // Throws std::invalid_argument if params.validate() fails.
  explicit SrUkf(const SrUkfParams& params = {});

  std::string_view name() const override { return "srukf"; }
  const SrUkfParams& params() const { return params_; }

  FilterStatus reset(const StateVector& x0, const StateMatrix& P0) override;
  FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) override;
  FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                      const MeasMatrix& R) override;
  FilterStatus setState(const StateVector& x) override;
  FilterStatus setState(const StateVector& x, const StateMatrix& P) override;

  const StateVector& state() const override { return x_; }
  // S S^T.
  StateMatrix covariance() const override;
  const MeasVector& lastInnovation() const override { return nu_; }
  const MeasMatrix& lastInnovationCovariance() const override { return Sz_full_; }

  // Lower-triangular square root S of the covariance.
  const StateMatrix& sqrtCovariance() const { return S_; }
  long fallbackCount() const { return fallbacks_; }

 private:
  using StateCompound =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3 * kMaxState, kMaxState>;
  using MeasCompound =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxState + kMaxMeas, kMaxMeas>;

  FilterStatus adopt(const StateVector& x, const StateMatrix& P);
  void drawSigmaPoints(const StateVector& x);
  // Lower factor of the compound's R^T R with a positive diagonal.
  template <class QR, class Out>
  static void lowerFactor(const QR& qr, int size, Out& out);
  // Adds W0(c) v v^T to the factor; applies the fallback for W0(c) < 0.
  template <class Mat, class Vec>
  bool centreTerm(Mat& L, Vec& v);

  SrUkfParams params_;
  SigmaLayout layout_;
  detail::InputChecks checks_;
  int n_ = 0;
  long fallbacks_ = 0;

  StateVector x_;
  StateMatrix S_;
  MeasVector nu_;
  MeasMatrix Sz_full_;

  StateVector x_new_;
  StateMatrix S_new_;
  MeasVector nu_new_;
  MeasMatrix Sz_;
  MeasVector zhat_;
  StateMatrix G_;
  SigmaMatrix X_;
  SigmaMatrix Y_;
  SigmaMatrix D_;
  MeasSigmaMatrix Z_;
  MeasSigmaMatrix DZ_;
  StateCompound A_;
  MeasCompound B_;
  Eigen::HouseholderQR<StateCompound> qr_state_;
  Eigen::HouseholderQR<MeasCompound> qr_meas_;
  GainMatrix Pxz_;
  MeasJacobian KT_;
  GainMatrix K_;
  GainMatrix U_;
  StateVector xin_;
  StateVector xout_;
  StateVector v_;
  MeasVector zin_;
  MeasVector zout_;
  MeasVector zref_;
  MeasVector r_;
  MeasVector vz_;
};

}  // namespace imanav::filters
