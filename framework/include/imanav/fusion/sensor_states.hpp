#pragma once
// The sensor error states that follow the 9 navigation states of eq. (2) in
// the framework's error-state filters (not in the paper; nav/error_model.hpp
// has their dynamics, docs/fusion.md "Sensor error states"): which of them a
// filter carries, their initial uncertainty and noise, and the correction
// they feed back into the samples. GnssInsFilter (absolute errors) and
// LocalFilter (relative errors of two IMUs) share this layout:
//   X[9..11] gyro bias, X[12..14] accelerometer bias, X[15..17] gyro scale,
//   X[18..20] accelerometer scale.
#include <Eigen/Core>

#include "imanav/filters/types.hpp"
#include "imanav/fusion/process_noise.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::fusion {

// Which sensor error states follow the 9 navigation states.
enum class SensorStates { kNone, kBiases, kBiasesAndScales };
const char* toString(SensorStates s);
int sensorStateCount(SensorStates s);

// The sensor error states' model and initial uncertainty (isotropic, 1 sigma).
struct SensorStateConfig {
  SensorStates states = SensorStates::kNone;
  nav::SensorStateModel model;                    // correlation rates (from the IMU noise model)
  double initial_gyro_bias_sigma = 4.8481e-4;     // rad/s (100 deg/h)
  double initial_accel_bias_sigma = 0.0980665;    // m/s^2 (10 mg)
  double initial_gyro_scale_sigma = 1e-3;         // 1 (1000 ppm)
  double initial_accel_scale_sigma = 1e-3;        // 1 (1000 ppm)
  ScaleFactorNoise scale_noise{1e-3, 1e-3};       // Gauss-Markov sigmas of the scale states
};

// The estimated sensor errors, removed from every sample:
//   compensated = (raw - bias) / (1 + scale), per axis.
struct SensorCorrection {
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();    // rad/s
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();   // m/s^2
  Eigen::Vector3d gyro_scale = Eigen::Vector3d::Zero();   // 1
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Zero();  // 1
  nav::ImuMeasurement apply(const nav::ImuMeasurement& raw) const;
  // Closed-loop feedback of the sensor states' estimate (the residual left
  // in the compensated samples): bias += residual bias, scale += residual scale.
  void absorb(const SensorCorrection& residual);
};

// P(0) of the sensor states: d(9..) = their initial variances (d has the filter's size).
void setSensorVariances(const SensorStateConfig& c, filters::StateVector& d);
// Qc of the sensor states: qc(9..) = their driving-noise PSDs.
void setSensorNoise(const ProcessNoise& q, filters::StateVector& qc);
// The sensor states of x as a SensorCorrection (zero for a 9- or 6-state x).
SensorCorrection sensorStatesOf(const filters::StateVector& x);

}  // namespace imanav::fusion
