#pragma once
// Process noise of the error-state filters, derived from the IMU stochastic
// model (nav/imu_noise.hpp). The paper's state has no bias states (sec. II.A:
// the calibration is assumed exact), so the residual bias instability and
// bias random walk are folded into the white-noise PSD over a correlation
// window T (docs/fusion.md, "Process noise"):
//   q = scale * (N^2 + (sigma_b^2 + K^2 T) T)
// with N the white noise, sigma_b the Gauss-Markov sigma, K the random walk.
#include "imanav/filters/types.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::fusion {

struct ProcessNoise {
  double gyro_psd = 0.0;   // attitude error PSD per axis [rad^2/s]
  double accel_psd = 0.0;  // velocity error PSD per axis [m^2/s^3]
};

// scale multiplies the variances: 2 for the difference of two IMUs (layer 1),
// 1/N for the mean of N IMUs (virtual IMU, IMA centroid).
ProcessNoise processNoiseFrom(const nav::ImuNoiseModel& model, double bias_window, double scale);

// Discrete Q over dt for the continuous model dX = F X + w, w ~ diag(qc):
// Qc dt + (F Qc + Qc F^T) dt^2/2 + F Qc F^T dt^3/3 (second-order Van Loan).
filters::StateMatrix discreteProcessNoise(const filters::StateMatrix& F, const filters::StateVector& qc, double dt);

}  // namespace imanav::fusion
