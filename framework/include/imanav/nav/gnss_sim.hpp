#pragma once
// GNSS position/velocity simulator driven by a truth trajectory.
//  - epochs: every truth sample whose timestamp is a multiple of the GNSS
//    period (integer nanoseconds), so fixes land exactly on IMU epochs;
//  - white position and velocity noise with ENU sigmas (position noise is
//    converted to latitude/longitude/height at the true position);
//  - latency: the fix stamped t describes the vehicle at t - latency
//    (unmodelled receiver delay; truth interpolated linearly between
//    samples when latency is not a multiple of the IMU period);
//  - outages: no fix is produced in [start, end);
//  - jumps: an ENU offset added to the position from `time` on, for
//    `duration` (<= 0: until the end);
//  - seeded: the same seed gives the same data (GaussianRng).
//
// YAML (io::loadGnssSimConfig in imanav/io/nav_yaml.hpp), every key optional:
//   rate: 1 Hz
//   seed: 7
//   position_sigma: {value: [2.5, 2.5, 5.0], unit: m}
//   velocity_sigma: {value: [0.1, 0.1, 0.2], unit: m/s}
//   latency: 50 ms
//   with_velocity: true
//   outages: [{start: 100 s, end: 130 s}]
//   jumps: [{time: 300 s, offset: {value: [5, -3, 0], unit: m}, duration: 10 s}]
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "imanav/nav/types.hpp"

namespace imanav::nav {

struct GnssOutage {
  Timestamp start = 0;
  Timestamp end = 0;  // exclusive
};

struct GnssJump {
  Timestamp time = 0;
  Eigen::Vector3d offset_enu = Eigen::Vector3d::Zero();  // m
  Timestamp duration = 0;                                // <= 0: permanent
};

struct GnssSimConfig {
  double rate = 1.0;                                             // Hz
  Eigen::Vector3d position_sigma_enu = Eigen::Vector3d(2.5, 2.5, 5.0);  // m
  Eigen::Vector3d velocity_sigma_enu = Eigen::Vector3d(0.1, 0.1, 0.2);  // m/s
  Timestamp latency = 0;
  bool with_velocity = true;
  std::vector<GnssOutage> outages;
  std::vector<GnssJump> jumps;
  std::uint64_t seed = 1;
};

// Simulates the fixes over a truth trajectory (uniformly sampled, sorted).
// Throws std::invalid_argument if the GNSS period is not a whole number of
// IMU periods or the configuration is inconsistent.
std::vector<GnssMeasurement> simulateGnss(const std::vector<TruthSample>& truth, const GnssSimConfig& config);

}  // namespace imanav::nav
