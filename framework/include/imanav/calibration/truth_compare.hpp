#pragma once
// Largest absolute error per parameter group of an estimated calibration
// against a known truth, on the identifiable combinations (calibrator.hpp):
//   accel_scale, gyro_scale   k = 1 + dK of every IMU;
//   accel_bias, gyro_bias     b of every IMU;
//   accel_nonorth, gyro_nonorth  theta of the reference IMU (its dA, dG);
//   misalignment              theta_A and theta_G of the other IMUs (dA + xi).
// theta of a triad is -vee(skew(K^-1 M)) of its eq. (1) matrix M.
#include <map>
#include <string>

#include "imanav/nav/imu_config.hpp"

namespace imanav::calibration {

using GroupErrors = std::map<std::string, double>;

// Both must have the same IMU count and reference IMU (std::invalid_argument).
GroupErrors compareCalibrations(const nav::ImuArrayCalibration& estimate, const nav::ImuArrayCalibration& truth);

// Identifiable rotation theta of one triad.
Eigen::Vector3d triadRotation(const nav::SensorTriadErrors& e);

std::string groupErrorsJson(const GroupErrors& errors);

}  // namespace imanav::calibration
