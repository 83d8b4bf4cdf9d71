#pragma once
// YAML files of the IMU error model (formats: docs/imu-error-model.md,
// examples: configs/calibration/). Errors are ConfigError naming
// file:line:column.
#include <string>
#include <vector>

#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::nav {

struct ImuArrayCalibration {
  int reference_imu = 0;
  std::vector<std::string> names;
  std::vector<ImuDeterministicErrors> imus;
};

// Deterministic errors of every IMU of an array (e.g. paper-table1.yaml).
ImuArrayCalibration loadImuArrayCalibration(const std::string& path);

// Stochastic error model (e.g. mems-noise.yaml).
ImuNoiseModel loadImuNoiseModel(const std::string& path);

}  // namespace imanav::nav
