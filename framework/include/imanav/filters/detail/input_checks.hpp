#pragma once
// Validation of every filter input, shared by all filters. The factorisation
// objects are members with fixed maximum size, so checking never allocates,
// and a successful check leaves the factor ready for reuse.
#include <Eigen/Cholesky>
#include <cmath>

#include "imanav/filters/models.hpp"
#include "imanav/filters/status.hpp"
#include "imanav/filters/types.hpp"

namespace imanav::filters {

// Tolerances of the input checks (part of every filter's params struct).
struct CheckParams {
  // A matrix is symmetric if max|A - A^T| <= symmetry_tolerance * max|A|.
  double symmetry_tolerance = 1e-9;
  // Q is positive semi-definite if every LDL^T pivot >= -psd_tolerance * max|Q|.
  double psd_tolerance = 1e-12;

  // Empty string if valid, otherwise the reason.
  const char* validate() const;
};

namespace detail {

// max|A - A^T| / max|A| (0 for the zero matrix).
template <class M>
double relativeAsymmetry(const M& A) {
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return 0.0;
  double worst = 0.0;
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = j + 1; i < A.rows(); ++i) {
      const double d = std::abs(A(i, j) - A(j, i));
      if (d > worst) worst = d;
    }
  return worst / scale;
}

// True if every coefficient of A is finite, without a branch per
// coefficient: x * 0 is 0 for a finite x and NaN for NaN or +-Inf, so one
// (vectorised) sum decides.
template <class M>
bool allFiniteFast(const M& A) {
  return (A.array() * 0.0).sum() == 0.0;
}

// A <- (A + A^T) / 2 in place.
template <class M>
void symmetrize(M& A) {
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = j + 1; i < A.rows(); ++i) {
      const double v = 0.5 * (A(i, j) + A(j, i));
      A(i, j) = v;
      A(j, i) = v;
    }
}

class InputChecks {
 public:
  explicit InputChecks(const CheckParams& params = {});

  // x finite with 1 <= size <= kMaxState; P size x size, finite, symmetric, PD.
  // On success stateLlt() holds the Cholesky factor of P.
  FilterStatus stateAndCovariance(const StateVector& x, const StateMatrix& P);
  // x finite with the given size.
  FilterStatus state(const StateVector& x, int n) const;
  // dt finite and > 0; model.dim() == n; Q n x n, finite, symmetric, PSD.
  FilterStatus process(const ProcessModel& model, const StateMatrix& Q, double dt, int n);
  // m = model.dim() in [1, kMaxMeas]; model.stateDim() in {0, n}; z size m and
  // finite; R m x m, finite, symmetric, PD. On success measLlt() holds chol(R).
  FilterStatus measurement(const MeasurementModel& model, const MeasVector& z, const MeasMatrix& R,
                           int n);
  // Symmetrise P in place and test it is positive definite (stateLlt() then holds chol(P)).
  bool symmetricPositiveDefinite(StateMatrix& P);

  const Eigen::LLT<StateMatrix>& stateLlt() const { return llt_state_; }
  const Eigen::LLT<MeasMatrix>& measLlt() const { return llt_meas_; }
  // A square root G of the last Q accepted by process(): G G^T = Q (its
  // Cholesky factor, or from LDL^T if Q is singular).
  void processNoiseSqrt(StateMatrix& G) const;

 private:
  CheckParams params_;
  Eigen::LLT<StateMatrix> llt_state_;
  Eigen::LDLT<StateMatrix> ldlt_q_;   // of the last Q that was not positive definite
  StateMatrix q_factor_;               // Cholesky factor of the last Q, if q_factor_valid_
  bool q_factor_valid_ = false;
  Eigen::LLT<MeasMatrix> llt_meas_;
  MeasMatrix last_r_;
  bool last_r_accepted_ = false;
};

}  // namespace detail
}  // namespace imanav::filters
