#pragma once
// The YAML files of the navigation models, read with the strict YAML reader
// (base/config_reader.hpp): IMU array calibration and IMU noise model (formats:
// docs/imu-error-model.md, examples: configs/calibration/), motion definition
// (configs/motion/paper-flight.yaml) and GNSS simulator settings (keys in
// nav/gnss_sim.hpp). Every error is a ConfigError naming file:line:column.
#include <string>

#include "imanav/nav/gnss_sim.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/motion.hpp"

namespace imanav::io {

// Deterministic errors of every IMU of an array (e.g. paper-table1.yaml).
nav::ImuArrayCalibration loadImuArrayCalibration(const std::string& path);

// Stochastic error model (e.g. mems-noise.yaml).
nav::ImuNoiseModel loadImuNoiseModel(const std::string& path);

// A motion definition, checked for feasibility on the IMU grid.
nav::MotionDefinition loadMotionDefinition(const std::string& path);

// GNSS simulator settings; every key is optional.
nav::GnssSimConfig loadGnssSimConfig(const std::string& path);

}  // namespace imanav::io
