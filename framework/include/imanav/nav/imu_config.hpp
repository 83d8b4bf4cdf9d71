#pragma once
// The deterministic errors of an IMU array, as read from its calibration
// YAML by io::loadImuArrayCalibration (imanav/io/nav_yaml.hpp).
#include <string>
#include <vector>

#include "imanav/nav/imu_error_model.hpp"

namespace imanav::nav {

struct ImuArrayCalibration {
  int reference_imu = 0;
  std::vector<std::string> names;
  std::vector<ImuDeterministicErrors> imus;
};

}  // namespace imanav::nav
