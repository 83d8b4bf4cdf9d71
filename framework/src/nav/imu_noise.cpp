#include "imanav/nav/imu_noise.hpp"

#include <algorithm>
#include <cmath>

namespace imanav::nav {

Eigen::Vector3d TriadNoiseProcess::apply(const Eigen::Vector3d& u, double dt, GaussianRng& rng) {
  const TriadNoise& m = model_;
  const bool markov = m.bias_instability > 0.0 && m.bias_correlation_time > 0.0;
  if (!started_) {
    // Start the Gauss-Markov process in its stationary distribution.
    if (markov) {
      for (int i = 0; i < 3; ++i) gm_(i) = m.bias_instability * rng();
    }
    started_ = true;
  } else {
    if (markov) {
      const double a = std::exp(-dt / m.bias_correlation_time);
      const double s = m.bias_instability * std::sqrt(1.0 - a * a);
      for (int i = 0; i < 3; ++i) gm_(i) = a * gm_(i) + s * rng();
    }
    if (m.random_walk > 0.0) {
      const double s = m.random_walk * std::sqrt(dt);
      for (int i = 0; i < 3; ++i) rw_(i) += s * rng();
    }
  }
  Eigen::Vector3d y = u + gm_ + rw_;
  if (m.white > 0.0) {
    const double s = m.white / std::sqrt(dt);
    for (int i = 0; i < 3; ++i) y(i) += s * rng();
  }
  if (m.range > 0.0) y = y.cwiseMax(-m.range).cwiseMin(m.range);
  if (m.quantization > 0.0) {
    for (int i = 0; i < 3; ++i) {
      const double inc = y(i) * dt + carry_(i);
      const double q = std::round(inc / m.quantization) * m.quantization;
      carry_(i) = inc - q;
      y(i) = q / dt;
    }
  }
  return y;
}

ImuSimulator::ImuSimulator(const ImuDeterministicErrors& errors, const ImuNoiseModel& noise, std::uint64_t seed)
    : errors_(errors), gyro_(noise.gyro), accel_(noise.accel), rng_(seed) {}

ImuMeasurement ImuSimulator::apply(const ImuMeasurement& truth, double dt) {
  ImuMeasurement raw = applyDeterministicErrors(truth, errors_);
  raw.gyro = gyro_.apply(raw.gyro, dt, rng_);
  raw.accel = accel_.apply(raw.accel, dt, rng_);
  return raw;
}

}  // namespace imanav::nav
