#pragma once
// Simulated data for the fusion tests: the paper flight (trimmed), the 5-IMU
// array with the Table 1 errors and MEMS noise, calibrated with the Table 1
// parameters (only the stochastic errors remain), a single IMU whose white
// noise variance is one fifth of an array IMU's (sec. III.B.2), GNSS fixes.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "imanav/nav/gnss_sim.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/types.hpp"

namespace fusion_test {

inline constexpr int kImus = 5;
using ArraySample = std::array<imanav::nav::ImuMeasurement, kImus>;

std::string sourcePath(const char* rel);
const imanav::nav::ImuArrayCalibration& table1();
const imanav::nav::ImuNoiseModel& memsNoise();
// Array-IMU noise with the white-noise variances scaled (single IMU: 0.2).
imanav::nav::ImuNoiseModel scaledWhiteNoise(const imanav::nav::ImuNoiseModel& m, double variance_scale);

// Paper flight truncated to `seconds` (cached per duration).
const std::vector<imanav::nav::TruthSample>& truth(double seconds);

struct ScenarioOptions {
  double seconds = 120.0;
  bool noise = true;
  std::uint64_t seed = 1;
  double single_white_variance_scale = 0.2;  // the paper's single IMU
  // Fault injection: gyro bias step added to one array IMU's calibrated data.
  int fault_imu = -1;
  double fault_time = 60.0;
  Eigen::Vector3d fault_gyro_bias = Eigen::Vector3d::Zero();  // rad/s
  imanav::nav::GnssSimConfig gnss;  // seed overwritten from `seed`
};

struct Scenario {
  const std::vector<imanav::nav::TruthSample>* truth = nullptr;
  std::vector<ArraySample> array;                // calibrated, per epoch
  std::vector<imanav::nav::ImuMeasurement> single;  // calibrated single IMU
  std::vector<imanav::nav::GnssMeasurement> gnss;
  imanav::nav::ImuNoiseModel array_noise;   // the filters' model of an array IMU
  imanav::nav::ImuNoiseModel single_noise;  // ... and of the single IMU
};

Scenario makeScenario(const ScenarioOptions& o);

struct Errors {
  double vel_rmse = 0.0;   // 3-D velocity error norm (eq. 29), RMS over epochs [m/s]
  double hpos_rmse = 0.0;  // horizontal position error, RMS [m]
  double max_hpos = 0.0;
  double max_att = 0.0;    // rad
  double us_per_epoch = 0.0;
};

// Runs an engine over the scenario: step(k) feeds IMU epoch k and the fixes
// at that epoch and returns the solution after them. RMS over k >= 1.
using Step = std::function<const imanav::nav::NavState&(std::size_t k)>;
Errors evaluate(const Scenario& s, const Step& step);

// GNSS alone, at its own epochs.
Errors gnssErrors(const Scenario& s);

}  // namespace fusion_test
