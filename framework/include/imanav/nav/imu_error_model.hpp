#pragma once
// Deterministic IMU array error model of eq. (1) and its exact inverse
// (calibration). Per IMU j and per sensor triad (accelerometer, gyroscope):
//
//   raw = K (I + [dA]) (I - [xi x]) R u + b          (eq. 1, noise-free part)
//
//  - K = diag(1 + dK) scale factors (Table 1 lists K = 1 + dK directly);
//  - [dA] the paper's non-orthogonality matrix
//        [   0    dA_z  -dA_y ]
//        [ -dA_z   0     dA_x ]   (= -[dA x], skew of the vector dA)
//        [  dA_y -dA_x    0   ];
//  - (I - [xi x]) the small-angle mounting misalignment: the sensor axes are
//    rotated by +xi relative to their nominal mounting. The paper writes
//    [xi]_x for this factor; taken literally (a singular skew matrix) it
//    would annihilate the signal, so it is read as the small rotation. The
//    reference IMU has xi = 0 (Table 1, column 1);
//  - R = R_(i)^(j) rotates reference-IMU vectors into IMU j axes (identity by
//    default: all IMUs nominally aligned);
//  - u the true specific force f^b / angular rate w_ib^b of the reference IMU
//    frame (lever arms between IMUs are not modelled, as in the paper);
//  - b the bias (nabla, epsilon).
#include <Eigen/Core>

#include "imanav/nav/error_model.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav {

struct SensorTriadErrors {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();             // K = 1 + dK (x, y, z)
  Eigen::Vector3d nonorthogonality = Eigen::Vector3d::Zero();  // dA_x, dA_y, dA_z [rad]
  Eigen::Vector3d misalignment = Eigen::Vector3d::Zero();      // xi_x, xi_y, xi_z [rad]
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();              // [m/s^2] or [rad/s]
};

struct ImuDeterministicErrors {
  SensorTriadErrors accel;
  SensorTriadErrors gyro;
  Eigen::Matrix3d rotation_from_reference = Eigen::Matrix3d::Identity();  // R_(i)^(j)
};

// The paper's [dA] / [dG] matrix from (dA_x, dA_y, dA_z).
Eigen::Matrix3d nonOrthogonalityMatrix(const Eigen::Vector3d& d);

// Full deterministic matrix M = K (I + [dA]) (I - [xi x]) R of one triad.
Eigen::Matrix3d triadMatrix(const SensorTriadErrors& e, const Eigen::Matrix3d& rotation_from_reference);

// Forward model (eq. 1 without noise): true reference-frame sample -> raw,
// raw = M u + b, with the matrices built once.
class ImuErrorApplier {
 public:
  explicit ImuErrorApplier(const ImuDeterministicErrors& e);
  ImuMeasurement apply(const ImuMeasurement& truth) const;

 private:
  Eigen::Matrix3d accel_matrix_;
  Eigen::Matrix3d gyro_matrix_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
};

// The same for a single sample.
ImuMeasurement applyDeterministicErrors(const ImuMeasurement& truth, const ImuDeterministicErrors& e);

// Calibration: exact inverse of the deterministic model, u = M^-1 (raw - b),
// i.e. raw IMU-j data back to the reference IMU frame.
class ImuCalibrator {
 public:
  explicit ImuCalibrator(const ImuDeterministicErrors& calibration);
  ImuMeasurement apply(const ImuMeasurement& raw) const;

 private:
  Eigen::Matrix3d accel_inverse_;
  Eigen::Matrix3d gyro_inverse_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
};

// Residual error left after calibrating data generated with `truth` using
// `calibration` (exact): corrected = (I + M_res) u + b_res, with
// M_res = Mc^-1 Mt - I and b_res = Mc^-1 (bt - bc). This is the B u input of
// the error model (error_model.hpp).
SensorErrorResidual residualAfterCalibration(const ImuDeterministicErrors& truth,
                                             const ImuDeterministicErrors& calibration);

}  // namespace imanav::nav
