#include "imanav/fusion/gnss_gate.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "imanav/filters/chi_square.hpp"

namespace imanav::fusion {

const char* toString(GateInflation i) {
  switch (i) {
    case GateInflation::kScale: return "scale";
    case GateInflation::kMeasuredStates: return "measured_states";
  }
  return "?";
}

GnssGate::GnssGate(const GnssGateConfig& config) : config_(config) {
  if (!(config.probability > 0.0 && config.probability < 1.0))
    throw std::invalid_argument("GnssGateConfig: probability must be in (0, 1)");
  if (config.arm_after < 0 || config.reopen_after < 0)
    throw std::invalid_argument("GnssGateConfig: arm_after and reopen_after must be >= 0");
  if (!(config.unarmed_limit >= 1.0)) throw std::invalid_argument("GnssGateConfig: unarmed_limit must be >= 1");
  gate3_ = filters::chiSquareQuantile(config.probability, 3.0);
  gate6_ = filters::chiSquareQuantile(config.probability, 6.0);
}

void GnssGate::restart() {
  consecutive_gated_ = 0;
  accepted_since_arm_ = 0;
  stats_ = GnssGateStats{};
}

GateAction GnssGate::check(double nis, int m) const {
  if (!config_.enabled || nis <= threshold(m)) return GateAction::kPass;
  if (!std::isfinite(nis)) return GateAction::kReject;
  if (!armed() && nis <= config_.unarmed_limit * threshold(m)) return GateAction::kBeforeArmed;
  if (config_.reopen_after > 0 && consecutive_gated_ >= config_.reopen_after) return GateAction::kReopen;
  return GateAction::kReject;
}

double GnssGate::nisScale(const filters::MeasMatrix& A, const filters::MeasMatrix& R, const filters::MeasVector& nu,
                          double target) {
  // Whitened by R = L L': NIS(alpha) = sum_i w_i^2 / (alpha lambda_i + 1)
  // with lambda, U the eigen-decomposition of L^-1 A L^-T and w = U' L^-1 nu;
  // decreasing and convex in alpha.
  const Eigen::LLT<filters::MeasMatrix> llt(R);
  if (llt.info() != Eigen::Success) return -1.0;
  const filters::MeasMatrix Li = llt.matrixL().solve(filters::MeasMatrix::Identity(R.rows(), R.cols()));
  const filters::MeasMatrix Aw = Li * A * Li.transpose();
  const Eigen::SelfAdjointEigenSolver<filters::MeasMatrix> eig(Aw);
  if (eig.info() != Eigen::Success) return -1.0;
  const filters::MeasVector lambda = eig.eigenvalues().cwiseMax(0.0);
  const filters::MeasVector w = eig.eigenvectors().transpose() * (Li * nu);
  const auto nis = [&](double a, double* slope) {
    double f = 0.0, d = 0.0;
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      const double q = 1.0 / (a * lambda(i) + 1.0);
      f += w(i) * w(i) * q;
      d -= w(i) * w(i) * lambda(i) * q * q;
    }
    if (slope) *slope = d;
    return f;
  };
  if (nis(1.0, nullptr) <= target) return 1.0;
  // Upper bound: NIS(alpha) <= (1/alpha) sum w_i^2 / lambda_i + the part outside the span of A.
  const double tiny = 1e-12 * std::max(1.0, lambda.maxCoeff());
  double outside = 0.0, inside = 0.0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (lambda(i) <= tiny) outside += w(i) * w(i);
    else inside += w(i) * w(i) / lambda(i);
  }
  if (!(outside < target)) return -1.0;
  double lo = 1.0, hi = std::max(1.0, inside / (target - outside));
  double a = hi;
  // Safeguarded Newton inside [lo, hi] (geometric bisection when a step leaves it).
  for (int it = 0; it < 200; ++it) {
    double slope = 0.0;
    const double f = nis(a, &slope);
    if (std::abs(f - target) <= 1e-10 * target) return a;
    if (f > target) lo = a;
    else hi = a;
    if (hi - lo <= 1e-12 * hi) break;
    double next = slope < 0.0 ? a - (f - target) / slope : -1.0;
    if (!(next > lo && next < hi)) next = std::sqrt(lo * hi);
    a = next;
  }
  return hi;
}

bool GnssGate::inflate(const filters::StateMatrix& P, const filters::MeasJacobian& H, const filters::MeasVector& nu,
                       const filters::MeasMatrix& R, filters::StateMatrix& out, double& scale) const {
  scale = 1.0;
  if (config_.inflation == GateInflation::kScale) {
    // Fading-memory covariance scaling (Fagin 1964; the fading factor of
    // Xia et al. 1994's adaptive filter): P := alpha P, the maximum-likelihood
    // alpha of this innovation when R << H P H' (then NIS(alpha) = m exactly).
    const filters::MeasMatrix A = H * P * H.transpose();
    scale = nisScale(A, R, nu, static_cast<double>(nu.size()));
    if (!(scale >= 1.0) || !std::isfinite(scale)) return false;
    out = scale * P;
    return true;
  }
  // Every measured state's variance at least the square of what this fix
  // says its error is, plus the fix's own variance; the correlations of
  // those states are dropped.
  out = P;
  for (Eigen::Index k = 0; k < H.rows(); ++k) {
    Eigen::Index i = 0;
    H.row(k).cwiseAbs().maxCoeff(&i);  // the state row k measures
    const double hk = H(k, i);
    const double need = (nu(k) * nu(k) + R(k, k)) / (hk * hk);
    if (need > out(i, i)) {
      const double keep = out(i, i);
      out.row(i).setZero();
      out.col(i).setZero();
      out(i, i) = std::max(need, keep);
    }
  }
  return out.allFinite();
}

void GnssGate::accepted(GateAction action) {
  ++stats_.accepted;
  ++accepted_since_arm_;
  if (action == GateAction::kBeforeArmed) ++stats_.before_armed;
  if (action == GateAction::kReopen) {
    ++stats_.reopened;
    accepted_since_arm_ = 1;  // disarmed again: this fix is the first of the new convergence
  }
  consecutive_gated_ = 0;
}

void GnssGate::gated(Timestamp t, double nis, int m) {
  ++stats_.gated;
  ++consecutive_gated_;
  if (stats_.first_gated_t < 0) {
    stats_.first_gated_t = t;
    stats_.first_gated_nis = nis;
    stats_.first_gated_threshold = threshold(m);
  }
}

}  // namespace imanav::fusion
