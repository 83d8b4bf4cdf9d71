#pragma once
// The chi-square innovation gate of every GNSS-aided filter (GnssInsFilter:
// layer 3's joint filter and the single-IMU and virtual-IMU baselines), in
// one class so that all of them decide alike (docs/fusion.md, "GNSS gate"):
//
//  * a fix is tested with NIS = nu' S^-1 nu against the chi-square quantile
//    of `probability` for its dimension m, S = H P H' + R (eq. 26);
//  * the gate is armed only after `arm_after` fixes were accepted since the
//    filter was reset (or re-opened): before, the covariance is the guess P0
//    and a fix above the gate says that P is too small, not that the fix is
//    wrong, so the fix is used and P raised to it (`before_armed`);
//  * after `reopen_after` consecutive gated fixes the next one re-opens the
//    gate: P raised to it, the fix used (`recovered`), the gate disarmed
//    again for `arm_after` fixes;
//  * "raised" is `inflation`: kScale multiplies the whole P (correlations
//    kept, so velocity and attitude are corrected with position) by the
//    smallest alpha >= 1 that makes this fix's NIS equal to m, its expected
//    value; kMeasuredStates (the behaviour before issue #15, kept for the
//    paper presets) raises only the measured states' variances and drops
//    their correlations.
//
// Nothing here allocates (fixed-maximum Eigen types).
#include <cstdint>

#include "imanav/filters/types.hpp"
#include "imanav/time.hpp"

namespace imanav::fusion {

enum class GateInflation {
  kScale,           // alpha P, NIS(alpha) = m
  kMeasuredStates,  // measured variances >= (nu^2 + R) / h^2, their correlations dropped
};

const char* toString(GateInflation i);

struct GnssGateConfig {
  bool enabled = true;
  double probability = 0.9999;
  // Accepted fixes before the gate may reject one (0: armed from the start).
  int arm_after = 20;
  // Before it is armed, a fix above the gate is used (with P raised) only if
  // its NIS is at most this many times the gate: the first covariance may be
  // too small by that much, a fix a thousand sigmas off is still an outlier
  // (a corrupt record, a multipath jump). Beyond, it is gated; reopen_after
  // such fixes in a row re-open the gate as when armed.
  double unarmed_limit = 1000.0;
  // Consecutive gated fixes after which the next one re-opens the gate (0: never).
  int reopen_after = 5;
  GateInflation inflation = GateInflation::kScale;
};

struct GnssGateStats {
  std::uint64_t accepted = 0;      // fixes used, all of them
  std::uint64_t gated = 0;         // rejected by the gate
  std::uint64_t reopened = 0;      // accepted by re-opening the gate
  std::uint64_t before_armed = 0;  // above the gate, accepted because it was not armed yet
  Timestamp first_gated_t = -1;    // -1: none
  double first_gated_nis = 0.0;
  double first_gated_threshold = 0.0;
};

enum class GateAction {
  kPass,         // NIS inside the gate (or the gate off): update
  kReject,       // gated: no update
  kBeforeArmed,  // above the gate, gate not armed, NIS within unarmed_limit: raise P, update
  kReopen,       // above the gate after reopen_after gated fixes: raise P, update
};

class GnssGate {
 public:
  // Throws std::invalid_argument for a probability outside (0, 1), a
  // negative count or an unarmed_limit below 1.
  explicit GnssGate(const GnssGateConfig& config);

  const GnssGateConfig& config() const { return config_; }
  // The filter was (re)initialised: not armed, no gated run, counts zero.
  void restart();
  // Chi-square quantile of `probability` for m = 3 or 6 degrees of freedom.
  double threshold(int m) const { return m == 6 ? gate6_ : gate3_; }
  bool armed() const { return accepted_since_arm_ >= config_.arm_after; }
  int consecutiveGated() const { return consecutive_gated_; }
  int acceptedSinceArm() const { return accepted_since_arm_; }

  // What to do with a fix of this NIS and dimension (no state change).
  GateAction check(double nis, int m) const;

  // P raised so that the fix (innovation nu, H, R) can be used after
  // kBeforeArmed / kReopen, by config().inflation. `scale` is alpha (kScale)
  // or 1. False if no finite raise exists (then the fix is not used).
  bool inflate(const filters::StateMatrix& P, const filters::MeasJacobian& H, const filters::MeasVector& nu,
               const filters::MeasMatrix& R, filters::StateMatrix& out, double& scale) const;

  // The alpha >= 1 with nu' (alpha A + R)^-1 nu = target (A = H P H') to a
  // relative 1e-10 of the NIS; 1 if the NIS is already below; a negative
  // value if no alpha reaches it (the innovation outside the span of A).
  static double nisScale(const filters::MeasMatrix& A, const filters::MeasMatrix& R, const filters::MeasVector& nu,
                         double target);

  // Book-keeping of the outcome: the fix was used after `action`, or gated.
  void accepted(GateAction action);
  void gated(Timestamp t, double nis, int m);

  const GnssGateStats& stats() const { return stats_; }

 private:
  GnssGateConfig config_;
  double gate3_ = 0.0, gate6_ = 0.0;
  int consecutive_gated_ = 0;
  int accepted_since_arm_ = 0;
  GnssGateStats stats_;
};

}  // namespace imanav::fusion
