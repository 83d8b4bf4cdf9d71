#include "imanav/nav/imu_noise.hpp"

#include <algorithm>
#include <cmath>

namespace imanav::nav {

const TriadNoiseProcess::Coefficients& TriadNoiseProcess::coefficients(double dt) {
  if (dt != coeff_.dt) {
    const TriadNoise& m = model_;
    coeff_.dt = dt;
    if (m.bias_correlation_time > 0.0) {
      coeff_.markov_a = std::exp(-dt / m.bias_correlation_time);
      coeff_.markov_s = m.bias_instability * std::sqrt(1.0 - coeff_.markov_a * coeff_.markov_a);
    }
    coeff_.walk_s = m.random_walk * std::sqrt(dt);
    coeff_.white_s = m.white / std::sqrt(dt);
  }
  return coeff_;
}

Eigen::Vector3d TriadNoiseProcess::apply(const Eigen::Vector3d& u, double dt, GaussianRng& rng) {
  const TriadNoise& m = model_;
  const Coefficients& c = coefficients(dt);
  const bool markov = m.bias_instability > 0.0 && m.bias_correlation_time > 0.0;
  if (!started_) {
    // Start the Gauss-Markov process in its stationary distribution.
    if (markov) {
      for (int i = 0; i < 3; ++i) gm_(i) = m.bias_instability * rng();
    }
    started_ = true;
  } else {
    if (markov) {
      for (int i = 0; i < 3; ++i) gm_(i) = c.markov_a * gm_(i) + c.markov_s * rng();
    }
    if (m.random_walk > 0.0) {
      for (int i = 0; i < 3; ++i) rw_(i) += c.walk_s * rng();
    }
  }
  Eigen::Vector3d y = u + gm_ + rw_;
  if (m.white > 0.0) {
    for (int i = 0; i < 3; ++i) y(i) += c.white_s * rng();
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
    : errors_(errors),
      gyro_(noise.gyro),
      accel_(noise.accel),
      rng_(seed) {}

ImuMeasurement ImuSimulator::apply(const ImuMeasurement& truth, double dt) {
  ImuMeasurement raw = errors_.apply(truth);
  raw.gyro = gyro_.apply(raw.gyro, dt, rng_);
  raw.accel = accel_.apply(raw.accel, dt, rng_);
  return raw;
}

}  // namespace imanav::nav
