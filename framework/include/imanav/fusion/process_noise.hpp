#pragma once
// Process noise of the error-state filters, derived from the IMU stochastic
// model (nav/imu_noise.hpp). The paper's state has no bias states (sec. II.A:
// the calibration is assumed exact), so the residual bias instability and
// bias random walk are folded into the white-noise PSD over a correlation
// window T (docs/fusion.md, "Process noise"):
//   q = scale * (N^2 + (sigma_b^2 + K^2 T) T)
// with N the white noise, sigma_b the Gauss-Markov sigma, K the random walk.
#include "imanav/filters/types.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::fusion {

struct ProcessNoise {
  double gyro_psd = 0.0;   // attitude error PSD per axis [rad^2/s]
  double accel_psd = 0.0;  // velocity error PSD per axis [m^2/s^3]
  // Driving-noise PSDs of the sensor error states (nav/error_model.hpp), per axis.
  double gyro_bias_psd = 0.0;    // [rad^2/s^3]
  double accel_bias_psd = 0.0;   // [m^2/s^5]
  double gyro_scale_psd = 0.0;   // [1/s]
  double accel_scale_psd = 0.0;  // [1/s]
};

// Gauss-Markov sigmas of the scale-factor states (the IMU noise model has
// none): steady-state 1 sigma [1], correlation times those of the biases.
struct ScaleFactorNoise {
  double gyro_sigma = 0.0;
  double accel_sigma = 0.0;
};

// scale multiplies the variances: 2 for the difference of two IMUs (layer 1),
// 1/N for the mean of N IMUs (virtual IMU, IMA centroid).
ProcessNoise processNoiseFrom(const nav::ImuNoiseModel& model, double bias_window, double scale);

// With sensor error states the biases are states, not folded into the white
// noise: attitude/velocity PSD = scale N^2; bias PSD = scale (2 sigma_b^2 / tau
// + K^2) (a first-order Gauss-Markov process of steady-state sigma_b plus the
// random walk; tau <= 0: the random walk only); scale-factor PSD = scale
// 2 sigma_s^2 / tau of the bias of the same sensor.
ProcessNoise processNoiseWithSensorStates(const nav::ImuNoiseModel& model, const ScaleFactorNoise& scales,
                                          double scale);
// The correlation rates (1/tau) of the sensor states from the noise model.
nav::SensorStateModel sensorStateModel(const nav::ImuNoiseModel& model);

// Discrete Q over dt for the continuous model dX = F X + w, w ~ diag(qc):
// Qc dt + (F Qc + Qc F^T) dt^2/2 + F Qc F^T dt^3/3 (second-order Van Loan).
filters::StateMatrix discreteProcessNoise(const filters::StateMatrix& F, const filters::StateVector& qc, double dt);

}  // namespace imanav::fusion
