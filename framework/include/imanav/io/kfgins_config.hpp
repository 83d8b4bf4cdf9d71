#pragma once
// A KF-GINS (i2Nav) configuration file (kf-gins.yaml), read strictly and
// converted to SI once, here: degrees, deg/h, mGal, ppm, deg/sqrt(h),
// m/s/sqrt(h) and hours become rad, rad/s, m/s^2, 1, rad/sqrt(s), m/s/sqrt(s)
// and s. Vectors keep KF-GINS's frames: NED for position sigmas and
// velocity, FRD body axes for biases, scales and the lever arm.
// `imanav import kfgins` turns it into an imanav pipeline (docs/kfgins.md).
#include <filesystem>
#include <optional>

#include <Eigen/Core>

namespace imanav::io {

struct KfGinsConfig {
  std::filesystem::path imu_path, gnss_path, output_path;  // as written (relative to the working directory)
  int imu_columns = 7;
  double imu_rate_hz = 200.0;
  double start_s = 0.0;                 // seconds of week
  std::optional<double> end_s;          // unset: endtime -1, to the end of the file
  Eigen::Vector3d init_llh = Eigen::Vector3d::Zero();        // rad, rad, m
  Eigen::Vector3d init_vel_ned = Eigen::Vector3d::Zero();    // m/s
  Eigen::Vector3d init_rpy = Eigen::Vector3d::Zero();        // roll, pitch, yaw rad
  Eigen::Vector3d gyro_bias_frd = Eigen::Vector3d::Zero();   // rad/s (initgyrbias)
  Eigen::Vector3d accel_bias_frd = Eigen::Vector3d::Zero();  // m/s^2 (initaccbias)
  Eigen::Vector3d gyro_scale_frd = Eigen::Vector3d::Zero();  // 1 (initgyrscale)
  Eigen::Vector3d accel_scale_frd = Eigen::Vector3d::Zero(); // 1 (initaccscale)
  Eigen::Vector3d pos_std_ned = Eigen::Vector3d::Zero();     // m (initposstd)
  Eigen::Vector3d vel_std_ned = Eigen::Vector3d::Zero();     // m/s (initvelstd)
  Eigen::Vector3d att_std_rpy = Eigen::Vector3d::Zero();     // rad (initattstd)
  // imunoise
  Eigen::Vector3d arw = Eigen::Vector3d::Zero();     // rad/sqrt(s)
  Eigen::Vector3d vrw = Eigen::Vector3d::Zero();     // m/s/sqrt(s)
  Eigen::Vector3d gbstd = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d abstd = Eigen::Vector3d::Zero();   // m/s^2
  Eigen::Vector3d gsstd = Eigen::Vector3d::Zero();   // 1
  Eigen::Vector3d asstd = Eigen::Vector3d::Zero();   // 1
  double corrtime_s = 3600.0;
  // initbgstd, initbastd, initsgstd, initsastd: P(0) of the sensor states
  // (KF-GINS: the imunoise values when absent).
  Eigen::Vector3d init_gyro_bias_std = Eigen::Vector3d::Zero();    // rad/s
  Eigen::Vector3d init_accel_bias_std = Eigen::Vector3d::Zero();   // m/s^2
  Eigen::Vector3d init_gyro_scale_std = Eigen::Vector3d::Zero();   // 1
  Eigen::Vector3d init_accel_scale_std = Eigen::Vector3d::Zero();  // 1
  Eigen::Vector3d antenna_lever_frd = Eigen::Vector3d::Zero();  // m
};

// Throws ConfigError at file:line:column for a missing, mistyped or unknown key.
KfGinsConfig loadKfGinsConfig(const std::filesystem::path& file);

}  // namespace imanav::io
