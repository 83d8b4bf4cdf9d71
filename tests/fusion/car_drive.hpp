#pragma once
// A simulated car drive as a real recording would give it: a 30 s static
// start, a road-like course of accelerations and turns, an uncalibrated
// industrial MEMS IMU (turn-on biases of hundreds of deg/h and milli-g, scale
// errors of hundreds of ppm, white noise and Gauss-Markov bias drift) and
// 4 Hz RTK-like fixes of the GNSS antenna (lever arm from the IMU), stamped
// 3.7 ms after an IMU epoch.
#include <cstdint>
#include <vector>

#include "imanav/nav/attitude.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/types.hpp"

namespace fusion_test {

struct CarDriveOptions {
  std::uint64_t seed = 1;
  bool scale_errors = true;  // scale-factor errors besides the biases
  Eigen::Vector3d lever_arm{0.3, 1.2, 1.1};  // IMU to antenna, R F U [m]
  // > 0: a stop of this length in the middle (after the 150 deg turn, at
  // 173 s: 8 s braking from 8 m/s, the stop, 8 s back to 8 m/s).
  double stop_s = 0.0;
  // Road vibration on the samples while moving: sinusoids of tenths of m/s^2
  // and deg/s at 6-13 Hz (random phases), full from 1 m/s.
  bool vibration = false;
  // The IMU mounted rotated in the car: its body frame's [roll, pitch, yaw]
  // in the vehicle frame (eq. 4 convention). Truth, samples and lever arm are
  // then of the IMU's frame (the vehicle frame is the unrotated course's).
  imanav::nav::EulerAngles mounting{};
};

struct CarDrive {
  std::vector<imanav::nav::TruthSample> truth;  // of the IMU, per epoch
  std::vector<imanav::nav::ImuMeasurement> imu;  // raw, per epoch (imu[0] at truth[0])
  std::vector<imanav::nav::GnssMeasurement> gnss;
  imanav::nav::ImuDeterministicErrors errors;   // the true turn-on errors
  imanav::nav::ImuNoiseModel noise;             // the simulated (and the filters') stochastic model
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();
  double static_s = 30.0;
  double stop_start = 0.0, stop_end = 0.0;  // the stop of stop_s [s from the start]
};

CarDrive makeCarDrive(const CarDriveOptions& o);

// Ten 15 s GNSS outages in the moving part, 15 s apart [s from the start].
struct Window {
  double start = 0.0, end = 0.0;
};
std::vector<Window> carDriveOutages();
// Is t [s] inside one of the windows [start, end)?
bool inWindows(const std::vector<Window>& windows, double t);

// The 1-sigma start uncertainty the drive tests give the filters started at
// the truth: 0.5/0.5/1 deg, 0.05 m/s, 0.05 m.
imanav::fusion::InitialUncertainty carDriveStartSigma();
// `count` outages of `length` s, the first from `first`, one every `every` s.
std::vector<Window> carDriveOutages(double first, double length, double every, int count);

}  // namespace fusion_test
