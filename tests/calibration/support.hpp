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

// The truth as a calibration without face normals sees it: the array frame is
// the reference accelerometer triad, so every triad's theta (truth_compare.hpp)
// loses the reference accelerometer's theta (first order; in IMU j's raw
// axes, i.e. rotated by its rotation_from_reference).
inline imanav::nav::ImuArrayCalibration inReferenceAccelFrame(imanav::nav::ImuArrayCalibration c) {
  const int ref = c.reference_imu;
  const Eigen::Vector3d frame = imanav::calibration::triadRotation(c.imus[ref].accel);
  for (int j = 0; j < static_cast<int>(c.imus.size()); ++j) {
    for (auto* t : {&c.imus[j].accel, &c.imus[j].gyro}) (j == ref ? t->nonorthogonality : t->misalignment) -= c.imus[j].rotation_from_reference * frame;
  }
  return c;
}

}  // namespace calib_test
