#pragma once
// Layer 1 of one IMU s != reference (sec. II.B): the local filter
// (local_filter.hpp, eqs. 2-3, 7-20) driven epoch by epoch. It owns what
// every form of layer 1 needs beyond the filter itself: the process noise of
// the difference of two IMUs, the priming epoch, dt between epochs, the
// closed-loop re-centring and the restart against a new reference. The
// `local_filter` node plugin and ThreeLayerEngine both run it.
#include <memory>

#include "imanav/fusion/local_filter.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::fusion {

struct LocalLayerConfig {
  nav::ImuNoiseModel imu_noise;  // one IMU of the array
  double bias_window = 1.0;      // s (process_noise.hpp)
  LocalFilterConfig filter;      // R and P0; its noise is derived from imu_noise
};

// Outcome of one epoch.
struct LocalStep {
  bool primed_only = false;       // the first epoch only records the solution
  bool restarted = false;         // restarted against a new reference (no predict/update)
  bool valid = false;             // predict and update succeeded with a finite NIS
  double nis = 0.0;
  filters::FilterStatus status;   // the failing step's status when !valid
};

class LocalLayer {
 public:
  LocalLayer(int imu_index, const LocalLayerConfig& config, std::unique_ptr<filters::Filter> filter);

  int imuIndex() const { return filter_.imuIndex(); }

  // X_s(0) = 0, P_s(0) at llh (eq. 8); the next epoch primes.
  void initialize(const Eigen::Vector3d& llh);

  // One epoch: eqs. (9)-(12) from the previous epoch's solution of IMU s to
  // nav_s with its calibrated sample, then eqs. (13)-(20) with Z_s of eq. (7)
  // against nav_ref. The first epoch after initialize() only primes. With
  // reference_switched (nav_ref is another IMU's than at the last epoch) the
  // filter restarts from the measured difference instead (restart()).
  LocalStep step(const nav::ImuMeasurement& sample, const nav::NavState& nav_s, const nav::NavState& nav_ref,
                 bool reference_switched = false);

  // Closed loop: IMU s and the reference restart from `fused`, so the
  // relative error is zero again (X_s = 0, P_s(0)).
  void recentre(const nav::NavState& fused);

  // Against a new reference: X_s(0) = x0 (the measured relative error),
  // P_s(0) at the reference's position; nav_s is the solution of this epoch.
  void restart(const nav::NavState& nav_s, const Eigen::Vector3d& reference_llh, const Vector9d& x0);

  Vector9d estimate() const { return filter_.estimate(); }
  filters::StateMatrix covariance() const { return filter_.covariance(); }
  const LocalFilter& filter() const { return filter_; }

 private:
  LocalFilter filter_;
  nav::NavState prev_nav_;
  bool primed_ = false;
};

}  // namespace imanav::fusion
