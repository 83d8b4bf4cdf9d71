#pragma once
// Off-line maximum-likelihood calibration of an IMU array (eq. 1) from a
// multi-position session (docs/calibration.md).
//
// Parameterisation, per IMU j and triad (accelerometer A, gyroscope G):
//   raw = diag(k) (I - [theta x]) u + b
// k = 1 + dK, b the bias, theta a small rotation of the triad w.r.t. the
// array frame. In eq. (1), (I + [dA]) = (I - [dA x]) and (I - [xi x]) are both
// small rotations, so only their combination theta = dA + xi (to first order)
// is identifiable. Reported as: reference IMU xi = 0, nonorthogonality = theta;
// other IMUs nonorthogonality = 0, misalignment = theta. The array frame is
// fixed by the face normals (when given) or else by the reference
// accelerometer triad (theta_A,ref = 0).
#include <stdexcept>
#include <string>
#include <vector>

#include "imanav/calibration/session.hpp"
#include "imanav/nav/imu_config.hpp"

namespace imanav::calibration {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationOptions {
  double motion_sigmas = 6.0;     // static check: accelerometer direction change between the halves [sigma]
  double outlier_factor = 5.0;    // post-fit: position residual > factor x median -> flagged
  double min_spread = 0.05;       // smallest eigenvalue of mean(u u^T) over positions
  int min_positions = 7;          // static positions needed without face normals (6 with)
  double max_gap = 60.0;          // longest rotation integrated between two positions [s]
  // With at least this many usable positions the accelerometer biases drift
  // linearly in time over the session (3 more parameters per IMU; the bias
  // reported is the session's mean, docs/calibration.md "Uncertainties").
  int drift_positions = 12;
  // Coarse mounting (mounting.hpp): a least-squares rotation within this of
  // one of the 24 signed axis permutations is snapped to it; else it is used
  // as it is (a general rotation).
  double max_mounting_deviation = 0.0873;  // [rad] (5 deg)
  // Plausibility of the estimate after the coarse mounting (an error naming the IMU):
  double max_scale_error = 0.1;     // |k - 1|
  double max_angle = 0.0873;        // |theta| per axis [rad] (5 deg)
  double max_accel_bias = 1.5;      // [m/s^2] (~150 mg), and below accel_range when given
  double max_gyro_bias = 0.35;      // [rad/s] (20 deg/s), and below gyro_range when given
};

struct TriadStd {
  Eigen::Vector3d scale = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();  // theta (see above)
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
};

struct PositionReport {
  int segment = 0;  // index into session.segments
  double start = 0.0, end = 0.0;
  double accel_rms = 0.0;     // residual RMS over all IMUs [m/s^2]
  double gyro_rms = 0.0;      // static gyro residual RMS over all IMUs [rad/s]
  double rotation_rms = 0.0;  // gravity-direction residual of the rotation to the next position [rad]
  std::string flag;           // empty = used; else why it was excluded
  std::string rotation_flag;  // why the rotation to the next position was not used (if so)
};

struct CalibrationResult {
  nav::ImuArrayCalibration estimate;
  std::vector<TriadStd> accel_std, gyro_std;  // one per IMU
  std::vector<PositionReport> positions;
  std::vector<std::string> warnings;
  bool frame_from_normals = false;
  int used_positions = 0, used_rotations = 0;
  double accel_sigma = 0.0;  // a-posteriori unit-weight std of the accelerometer fit
  double gyro_sigma = 0.0;
  bool segments_detected = false;  // the session had no segments: found by detectSegments
  std::string detection;           // its summary line (segment_detection.hpp)
  std::vector<std::string> mountings;  // per IMU, the coarse rotation found, for the log
};

// IMU j's name as given in imu_names, else "IMU<j>".
std::string imuName(const CalibrationSession& session, int j);

// Throws CalibrationError when the session cannot give a trustworthy answer
// (too few usable positions, degenerate orientations, no usable rotation,
// data in the wrong units, an implausible estimate). Without segments the
// static positions are detected (segment_detection.hpp). Each IMU's coarse
// mounting (a signed axis permutation or a general rotation) is estimated
// from the static positions and reported as rotation_from_reference; scale,
// theta and bias are in the IMU's raw axes (eq. 1 with R).
CalibrationResult calibrateArray(const CalibrationSession& session, const CalibrationOptions& options = {});

}  // namespace imanav::calibration
