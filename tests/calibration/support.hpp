#pragma once
// Shared set-up of the calibration tests: Table 1 array, MEMS noise, sessions.
#include <string>

#include "imanav/calibration/calibrator.hpp"
#include "imanav/calibration/session_sim.hpp"
#include "imanav/calibration/truth_compare.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/imu_config.hpp"

namespace calib_test {

inline std::string sourcePath(const char* rel) { return std::string(IMANAV_SOURCE_DIR) + "/" + rel; }

inline imanav::calibration::SessionSimConfig table1Config(std::uint64_t seed) {
  imanav::calibration::SessionSimConfig c;
  c.calibration = imanav::io::loadImuArrayCalibration(sourcePath("configs/calibration/paper-table1.yaml"));
  c.noise = imanav::io::loadImuNoiseModel(sourcePath("configs/calibration/mems-noise.yaml"));
  c.seed = seed;
  return c;
}

}  // namespace calib_test
