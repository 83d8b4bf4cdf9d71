#pragma once
// Simulated calibration session: the array sits with each face of a Platonic
// solid up in turn (static dwell), then rotates to the next face (smooth
// rotation about a fixed body axis plus a twist about the vertical). Raw data
// follow eq. (1) (nav::applyDeterministicErrors) plus the stochastic model
// (nav::TriadNoiseProcess, same order and seeding as nav::ImuSimulator).
#include <cstdint>
#include <vector>

#include "imanav/calibration/session.hpp"
#include "imanav/calibration/solids.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::calibration {

struct SessionSimConfig {
  Solid solid = Solid::kIcosahedron;
  std::vector<Eigen::Vector3d> custom_normals;  // replaces the solid's normals when not empty
  nav::ImuArrayCalibration calibration;         // true eq. (1) errors
  nav::ImuNoiseModel noise;
  std::uint64_t seed = 1;
  int imu_count = 0;            // 0 = every IMU of the calibration
  double dwell = 10.0;          // static time per position [s]
  double rotation_time = 1.0;   // [s]
  double max_twist = 0.8;       // twist about the vertical per rotation, uniform in +-max [rad]
  double imu_rate = 100.0;      // [Hz]
  double latitude = 0.5461;     // [rad] (31.29 deg, as configs/motion/paper-flight.yaml)
  double height = 0.0;          // [m]
};

struct SimulatedSession {
  CalibrationSession session;
  nav::ImuArrayCalibration truth;      // the eq. (1) errors used
  nav::ImuArrayCalibration effective;  // truth with biases + mean stochastic bias over the static samples
};

SimulatedSession simulateSession(const SessionSimConfig& config);

}  // namespace imanav::calibration
