#pragma once
// Coarse mounting of each IMU of an array relative to the reference IMU
// (docs/calibration.md, "Any mounting"): R = R_(i)^(j) of eq. (1), reference
// axes -> IMU j axes, from the mean specific force of the static positions.
// The fine misalignment stays an estimated parameter of the fit.
#include <Eigen/Core>
#include <vector>

namespace imanav::calibration {

struct MountingEstimate {
  Eigen::Matrix3d fit = Eigen::Matrix3d::Identity();      // least-squares rotation (Kabsch)
  Eigen::Matrix3d nearest = Eigen::Matrix3d::Identity();  // nearest of the 24 signed axis permutations
  double distance = 0.0;  // rotation angle between fit and nearest [rad]
};

// Orthogonal Procrustes (Kabsch) fit of y_p - mean(y) = R (x_p - mean(x)):
// x the reference IMU's mean specific force per position, y IMU j's (the
// centring removes both biases). Needs >= 3 positions not on one line.
MountingEstimate estimateMounting(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& imu);

// The signed axis permutation (det +1) closest to a rotation.
Eigen::Matrix3d nearestAxisPermutation(const Eigen::Matrix3d& r);

// R as rotation_from_reference is written (docs/imu-error-model.md): the
// Euler angles (eq. 4) [yaw, pitch, roll] of C_j^ref = R^T [rad], each in
// (-pi, pi] and without -0, as io::loadImuArrayCalibration reads them back.
Eigen::Vector3d mountingAngles(const Eigen::Matrix3d& r);

// The inverse of mountingAngles: R from [yaw, pitch, roll] [rad].
Eigen::Matrix3d mountingFromAngles(const Eigen::Vector3d& yaw_pitch_roll);

// Rotation angle of a^T b [rad].
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace imanav::calibration
