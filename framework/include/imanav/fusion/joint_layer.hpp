#pragma once
// Layer 3, the GPS-IMA joint optimization layer (sec. II.D), epoch by epoch:
// the joint filter (joint_filter.hpp, eqs. 24-28) predicted with the mean
// calibrated sample of the IMUs in the array about the layer-2 output
// Y*_IMA, updated with the GNSS fix due at the epoch (held in a PendingFix
// until then, through the chi-square gate of GnssInsConfig), and, in the
// closed-loop reading, the feedback: when the IMUs are to be re-centred on
// Y* (at every fix and at least every recentre_period). The `joint_filter`
// node plugin and ThreeLayerEngine both run it.
#include <cstdint>
#include <memory>
#include <optional>

#include "imanav/fusion/joint_filter.hpp"
#include "imanav/fusion/pending_fix.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::fusion {

struct JointLayerConfig {
  int imu_count = 5;             // S + 1: the Q of the mean of S + 1 IMUs
  nav::ImuNoiseModel imu_noise;  // one IMU of the array
  double bias_window = 10.0;     // s (process_noise.hpp)
  GnssInsConfig filter;          // its noise is derived from imu_noise
  bool closed_loop = true;       // feedback of Y* into the IMUs
  double recentre_period = 1.0;  // s, closed loop
};

// Outcome of one epoch.
struct JointStep {
  nav::NavState solution;    // Y*, eqs. (27)-(28)
  GnssDecision decision;     // of the fix used at this epoch (verdict kNone without one)
  bool fix_used = false;
  bool recentre = false;     // closed loop: re-centre the IMUs on `solution` now
};

// Mean of the gyro and accelerometer samples of the IMUs with use[i]; the
// other fields (time, index) from samples[base]. samples[base] itself if no
// IMU is used.
nav::ImuMeasurement meanSample(const nav::ImuMeasurement* samples, const bool* use, int n, int base);

class JointLayer {
 public:
  // Throws std::invalid_argument for an imu_count out of range or a
  // non-positive recentre_period.
  JointLayer(const JointLayerConfig& config, std::unique_ptr<filters::Filter> filter);

  const JointLayerConfig& config() const { return config_; }

  // X'(0) = 0, P'(0) at the initial position (eq. 8), from the filter
  // config or from sigma when given; no fix held.
  void initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma = std::nullopt);

  // eq. (25) (eq. 3 with 9 states) from the previous epoch's Y*_IMA to
  // y_star_ima with the epoch's mean sample over dt.
  filters::FilterStatus predict(const nav::NavState& y_star_ima, const nav::ImuMeasurement& mean_sample, double dt);
  // eq. (26) about y_star_ima; counts accepted and rejected fixes.
  GnssDecision update(const nav::NavState& y_star_ima, const nav::GnssMeasurement& fix);
  // eqs. (27)-(28), stamped t.
  nav::NavState output(const nav::NavState& y_star_ima, const nav::NavState& y_ima_hat, Timestamp t) const;

  // One epoch: predict, the held fix if due at t (update), the output and
  // whether the closed loop re-centres now (then call recentred()).
  JointStep step(const nav::NavState& y_star_ima, const nav::NavState& y_ima_hat,
                 const nav::ImuMeasurement& mean_sample, double dt);
  // The IMUs were re-centred on `solution` (and, with sensor states, the
  // engine took sensorError() into its correction): the joint error is zero
  // again and the next prediction starts from it.
  void recentred(const nav::NavState& solution);
  // Closed loop: is a re-centring due at t (after a fix, or the period)?
  bool recentreDue(Timestamp t, bool fix_used) const;

  void holdFix(const nav::GnssMeasurement& fix) { pending_.hold(fix); }
  const PendingFix& pendingFix() const { return pending_; }

  const JointFilter& filter() const { return filter_; }
  Vector9d error() const { return filter_.error(); }
  // The sensor states' estimate for the array's mean sample (zero without them).
  SensorCorrection sensorError() const { return filter_.core().sensorError(); }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t recentres() const { return recentres_; }

 private:
  JointLayerConfig config_;
  JointFilter filter_;
  PendingFix pending_;
  nav::NavState prev_nominal_;
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();  // of the last mean sample (lever arm)
  Timestamp last_recentre_ = 0;
  std::uint64_t accepted_ = 0, rejected_ = 0, recentres_ = 0;
};

}  // namespace imanav::fusion
