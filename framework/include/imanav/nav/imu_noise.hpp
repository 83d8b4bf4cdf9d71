#pragma once
// Stochastic IMU errors, per sensor triad (all axes independent):
//  - white noise: angle / velocity random walk N, sample sigma N / sqrt(dt);
//  - bias instability as a first-order Gauss-Markov process (sigma, tau),
//    exactly discretized: b_k = e^(-dt/tau) b_{k-1} + sigma sqrt(1-e^(-2dt/tau)) w;
//  - rate / acceleration random walk K: b_k = b_{k-1} + K sqrt(dt) w;
//  - quantization of the increments (rate * dt) with quantum q, the rounding
//    residual carried to the next sample (as an integrating IMU does);
//  - saturation: each axis of the mean rate clipped to +-range.
// Deterministic per seed; allocation-free per sample.
#include <Eigen/Core>
#include <cstdint>

#include "imanav/base/gaussian.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav {

struct TriadNoise {
  double white = 0.0;                  // gyro ARW [rad/sqrt(s)] | accel VRW [m/s/sqrt(s)]
  double bias_instability = 0.0;       // Gauss-Markov sigma [rad/s] | [m/s^2]
  double bias_correlation_time = 0.0;  // tau [s]; <= 0 disables the Gauss-Markov term
  double random_walk = 0.0;            // RRW [rad/s/sqrt(s)] | [m/s^2/sqrt(s)]
  double quantization = 0.0;           // increment quantum [rad] | [m/s]; 0 = off
  double range = 0.0;                  // saturation [rad/s] | [m/s^2]; 0 = off
};

struct ImuNoiseModel {
  TriadNoise gyro;
  TriadNoise accel;
};

// One triad's stochastic state.
class TriadNoiseProcess {
 public:
  explicit TriadNoiseProcess(const TriadNoise& model = {}) : model_(model) {}
  // Corrupts the noise-free mean value u over an interval dt.
  Eigen::Vector3d apply(const Eigen::Vector3d& u, double dt, GaussianRng& rng);
  const Eigen::Vector3d& markovBias() const { return gm_; }
  const Eigen::Vector3d& randomWalkBias() const { return rw_; }

 private:
  TriadNoise model_;
  Eigen::Vector3d gm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rw_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d carry_ = Eigen::Vector3d::Zero();
  bool started_ = false;
  // Per-interval coefficients, recomputed only when dt changes.
  struct Coefficients {
    double dt = -1.0;
    double markov_a = 0.0, markov_s = 0.0, walk_s = 0.0, white_s = 0.0;
  };
  const Coefficients& coefficients(double dt);
  Coefficients coeff_;
};

// Simulates one IMU of the array: eq. (1) deterministic errors then noise.
class ImuSimulator {
 public:
  ImuSimulator(const ImuDeterministicErrors& errors, const ImuNoiseModel& noise, std::uint64_t seed);

  // truth: error-free reference-frame sample (mean over its interval dt).
  ImuMeasurement apply(const ImuMeasurement& truth, double dt);

 private:
  ImuErrorApplier errors_;
  TriadNoiseProcess gyro_;
  TriadNoiseProcess accel_;
  GaussianRng rng_;
};

}  // namespace imanav::nav
