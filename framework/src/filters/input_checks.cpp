#include "imanav/filters/detail/input_checks.hpp"

#include <cmath>

#include "imanav/filters/detail/small_cholesky.hpp"

namespace imanav::filters {

const char* CheckParams::validate() const {
  if (!(symmetry_tolerance >= 0.0 && std::isfinite(symmetry_tolerance)))
    return "symmetry_tolerance must be finite and >= 0";
  if (!(psd_tolerance >= 0.0 && std::isfinite(psd_tolerance)))
    return "psd_tolerance must be finite and >= 0";
  return "";
}

namespace detail {
namespace {

// Finite, symmetric within tolerance, and positive definite: the Cholesky
// factor into L proves the last. On fixed-size types for the common sizes
// (one copy of A, loops the compiler unrolls). The status code says which
// check failed: Success, NonFiniteInput, NotSymmetric (asymmetry beyond
// tolerance) or NotPositiveDefinite (Cholesky failed, maybe still PSD).
enum class MatrixCheck { Success, NonFinite, NotSymmetric, NotPositiveDefinite };

template <int N>
MatrixCheck checkAndFactorSized(const StateMatrix& A_in, double symmetry_tolerance, StateMatrix& L) {
  constexpr int kMax = N == Eigen::Dynamic ? kMaxState : N;
  Eigen::Matrix<double, N, N, 0, kMax, kMax> A = A_in;
  if (!allFiniteFast(A)) return MatrixCheck::NonFinite;
  if (relativeAsymmetry(A) > symmetry_tolerance) return MatrixCheck::NotSymmetric;
  if (!choleskyLowerInPlace(A)) return MatrixCheck::NotPositiveDefinite;
  L = A;
  return MatrixCheck::Success;
}

MatrixCheck checkAndFactor(const StateMatrix& A, double symmetry_tolerance, StateMatrix& L) {
  switch (A.rows()) {
    case 9: return checkAndFactorSized<9>(A, symmetry_tolerance, L);
    case 6: return checkAndFactorSized<6>(A, symmetry_tolerance, L);
    case 15: return checkAndFactorSized<15>(A, symmetry_tolerance, L);
    case 21: return checkAndFactorSized<21>(A, symmetry_tolerance, L);
    default: return checkAndFactorSized<Eigen::Dynamic>(A, symmetry_tolerance, L);
  }
}

}  // namespace

InputChecks::InputChecks(const CheckParams& params)
    : params_(params),
      llt_state_(kMaxState),
      ldlt_q_(kMaxState),
      llt_meas_(kMaxMeas) {}

FilterStatus InputChecks::state(const StateVector& x, int n) const {
  if (x.size() != n)
    return FilterStatus::error(StatusCode::DimensionMismatch, "state has size %d, filter has %d",
                               static_cast<int>(x.size()), n);
  if (!x.allFinite()) return FilterStatus::error(StatusCode::NonFiniteInput, "state not finite");
  return FilterStatus::success();
}

FilterStatus InputChecks::stateAndCovariance(const StateVector& x, const StateMatrix& P) {
  const int n = static_cast<int>(x.size());
  if (n < 1 || n > kMaxState)
    return FilterStatus::error(StatusCode::DimensionMismatch, "state size %d not in [1, %d]", n,
                               kMaxState);
  if (P.rows() != n || P.cols() != n)
    return FilterStatus::error(StatusCode::DimensionMismatch, "P is %dx%d, state has size %d",
                               static_cast<int>(P.rows()), static_cast<int>(P.cols()), n);
  if (!x.allFinite()) return FilterStatus::error(StatusCode::NonFiniteInput, "state not finite");
  if (!P.allFinite()) return FilterStatus::error(StatusCode::NonFiniteInput, "P not finite");
  if (relativeAsymmetry(P) > params_.symmetry_tolerance)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "P not symmetric");
  llt_state_.compute(P);
  if (llt_state_.info() != Eigen::Success)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "P not positive definite");
  return FilterStatus::success();
}

FilterStatus InputChecks::process(const ProcessModel& model, const StateMatrix& Q, double dt,
                                  int n) {
  if (!std::isfinite(dt) || dt <= 0.0)
    return FilterStatus::error(StatusCode::InvalidTimeStep, "dt = %g, must be finite and > 0", dt);
  if (n < 1) return FilterStatus::error(StatusCode::DimensionMismatch, "filter not initialised");
  if (model.dim() != n)
    return FilterStatus::error(StatusCode::DimensionMismatch, "process model dim %d, state %d",
                               model.dim(), n);
  if (Q.rows() != n || Q.cols() != n)
    return FilterStatus::error(StatusCode::DimensionMismatch, "Q is %dx%d, state has size %d",
                               static_cast<int>(Q.rows()), static_cast<int>(Q.cols()), n);
  // A positive definite Q (the usual case) is proven so by its Cholesky
  // factor, which is also the square root processNoiseSqrt() gives; only
  // otherwise the pivoted LDL^T decides semi-definiteness.
  const MatrixCheck q = checkAndFactor(Q, params_.symmetry_tolerance, q_factor_);
  q_factor_valid_ = q == MatrixCheck::Success;
  if (q == MatrixCheck::NonFinite) return FilterStatus::error(StatusCode::NonFiniteInput, "Q not finite");
  if (q == MatrixCheck::NotSymmetric)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "Q not symmetric");
  if (q_factor_valid_) return FilterStatus::success();
  ldlt_q_.compute(Q);
  const double floor = -params_.psd_tolerance * Q.cwiseAbs().maxCoeff();
  if (ldlt_q_.info() != Eigen::Success || ldlt_q_.vectorD().minCoeff() < floor)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "Q not positive semi-definite");
  return FilterStatus::success();
}

FilterStatus InputChecks::measurement(const MeasurementModel& model, const MeasVector& z,
                                      const MeasMatrix& R, int n) {
  if (n < 1) return FilterStatus::error(StatusCode::DimensionMismatch, "filter not initialised");
  const int m = model.dim();
  if (m < 1 || m > kMaxMeas)
    return FilterStatus::error(StatusCode::DimensionMismatch, "measurement dim %d not in [1, %d]",
                               m, kMaxMeas);
  if (model.stateDim() != 0 && model.stateDim() != n)
    return FilterStatus::error(StatusCode::DimensionMismatch,
                               "measurement model expects state %d, filter has %d",
                               model.stateDim(), n);
  if (z.size() != m)
    return FilterStatus::error(StatusCode::DimensionMismatch, "z has size %d, model dim %d",
                               static_cast<int>(z.size()), m);
  if (R.rows() != m || R.cols() != m)
    return FilterStatus::error(StatusCode::DimensionMismatch, "R is %dx%d, model dim %d",
                               static_cast<int>(R.rows()), static_cast<int>(R.cols()), m);
  if (!z.allFinite()) return FilterStatus::error(StatusCode::NonFiniteInput, "z not finite");
  // A filter's R rarely changes: the one accepted last (bit for bit) has
  // passed the checks below and llt_meas_ still holds its factor.
  if (last_r_accepted_ && R.rows() == last_r_.rows() && R == last_r_) return FilterStatus::success();
  last_r_accepted_ = false;
  if (!R.allFinite()) return FilterStatus::error(StatusCode::NonFiniteInput, "R not finite");
  if (relativeAsymmetry(R) > params_.symmetry_tolerance)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "R not symmetric");
  llt_meas_.compute(R);
  if (llt_meas_.info() != Eigen::Success)
    return FilterStatus::error(StatusCode::NotPositiveDefinite, "R not positive definite");
  last_r_ = R;
  last_r_accepted_ = true;
  return FilterStatus::success();
}

bool InputChecks::symmetricPositiveDefinite(StateMatrix& P) {
  if (!P.allFinite()) return false;
  symmetrize(P);
  llt_state_.compute(P);
  return llt_state_.info() == Eigen::Success;
}

void InputChecks::processNoiseSqrt(StateMatrix& G) const {
  if (q_factor_valid_) {
    G = q_factor_;
    return;
  }
  const Eigen::Index n = ldlt_q_.rows();
  G = ldlt_q_.matrixL();
  for (Eigen::Index j = 0; j < n; ++j) G.col(j) *= std::sqrt(std::max(ldlt_q_.vectorD()(j), 0.0));
  G = ldlt_q_.transpositionsP().transpose() * G;
}

}  // namespace detail
}  // namespace imanav::filters
