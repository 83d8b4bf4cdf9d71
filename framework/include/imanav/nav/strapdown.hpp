#pragma once
// Strapdown inertial mechanization in the local-level ENU frame (docs/frames.md).
//
// Per IMU interval (t_{k-1}, t_k], with the angle and velocity increments
// dtheta_k = gyro*dt, dv_k = accel*dt of the current and previous sample:
//  - velocity: rotation compensation in Savage's closed form (dtheta x dv / 2
//    + dtheta x (dtheta x dv) / 6 + ..., exact for constant rate and specific
//    force) and the two-sample sculling correction,
//    n-frame rotation over the interval, gravity and Coriolis at the interval
//    mid-point (position/velocity extrapolated, then recomputed);
//  - position: trapezoidal velocity, earth radii at the mid-point position;
//  - attitude: quaternion, two-sample coning correction
//    phi = dtheta_k + dtheta_{k-1} x dtheta_k / 12, n-frame rotation by
//    (omega_ie^n + omega_en^n) dt evaluated at the mid-point.
// This follows KF-GINS (Wuhan University) / Savage, rewritten for ENU. The
// update allocates nothing (fixed-size Eigen only).
#include <Eigen/Core>

#include "imanav/nav/types.hpp"

namespace imanav::nav {

enum class StrapdownStatus {
  kUpdated,         // state propagated to the sample time
  kPrimed,          // first sample after initialize(): stored, state not propagated
  kNotInitialized,  // initialize() was never called
  kBadTime,         // dt <= 0 (sample not newer than the state)
  kNonFinite,       // NaN / Inf in the sample or in the propagated state
};

class Strapdown {
 public:
  // Sets the state and forgets the IMU history. The next sample primes the
  // mechanization: its increments seed the coning/sculling corrections and
  // the state is taken as valid at that sample's timestamp.
  void initialize(const NavState& state);

  // Propagates the state to m.t. On any status other than kUpdated/kPrimed
  // the state and the IMU history are left unchanged.
  StrapdownStatus update(const ImuMeasurement& m);

  const NavState& state() const { return state_; }
  bool initialized() const { return initialized_; }
  bool primed() const { return primed_; }

  // Replaces the navigation state but keeps the IMU history (time must match
  // the last processed sample for the corrections to stay meaningful).
  void resetState(const NavState& state) { state_ = state; }

  // Closed-loop feedback of an estimated error state (eq. 2 convention:
  // estimate = truth + error; C_b^n,est = exp(-[phi x]) C_b^n,true):
  // q <- exp(phi) q, v <- v - dv, llh <- llh - dpos with dpos = [dL, dlambda, dh].
  void applyCorrection(const Eigen::Vector3d& phi, const Eigen::Vector3d& dv, const Eigen::Vector3d& dpos);

 private:
  NavState state_;
  Eigen::Vector3d prev_gyro_ = Eigen::Vector3d::Zero();   // mean rate of the previous sample
  Eigen::Vector3d prev_accel_ = Eigen::Vector3d::Zero();  // mean specific force of the previous sample
  double prev_dt_ = 0.0;                                  // its interval; <= 0 right after priming
  bool initialized_ = false;
  bool primed_ = false;
};

}  // namespace imanav::nav
