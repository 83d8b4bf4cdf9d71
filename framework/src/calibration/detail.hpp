#pragma once
// Internal pieces of the calibrator (not installed).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "imanav/calibration/calibrator.hpp"

namespace imanav::calibration::detail {

// Weighted nonlinear least squares: minimise |r(x)|^2 (r already whitened)
// with Eigen's Levenberg-Marquardt; covariance = s^2 (J^T J)^-1,
// s^2 = |r|^2 / (m - n), J by central differences at the solution.
struct LsqResult {
  Eigen::VectorXd x;
  Eigen::MatrixXd covariance;
  double sigma2 = 0.0;
  bool converged = false;
};
using Residuals = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;
LsqResult solveLsq(int residual_count, const Residuals& f, const Eigen::VectorXd& x0);

// Per static segment and IMU: means and white-noise sigmas.
struct StaticStats {
  int segment = 0;
  std::vector<Eigen::Vector3d> accel, gyro;        // means per IMU
  std::vector<double> accel_sigma, gyro_sigma;     // per-sample sigma (from first differences)
  std::vector<int> samples;
  bool has_normal = false;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  std::string flag;
};
StaticStats staticStats(const CalibrationSession& s, int segment, const CalibrationOptions& o);

// Raw gyro samples of IMU j strictly after t0 up to t1, with their intervals [s].
struct GyroRun {
  std::vector<Eigen::Vector3d> w;
  std::vector<double> dt;
};
GyroRun gyroRun(const std::vector<nav::ImuMeasurement>& samples, Timestamp t0, Timestamp t1, double nominal_dt);

// Triad model diag(k) (I - [theta x]) (calibrator.hpp).
Eigen::Matrix3d triadModel(const Eigen::Vector3d& k, const Eigen::Vector3d& theta);

// Accelerometers of all IMUs jointly, positions' gravity directions as nuisance.
struct AccelFit {
  std::vector<Eigen::Vector3d> k, theta, bias;
  std::vector<TriadStd> std;
  std::vector<Eigen::Vector3d> up;      // per used position, array frame
  std::vector<double> rms, normalized;  // per used position
  double sigma = 0.0;
};
AccelFit fitAccelerometers(const std::vector<const StaticStats*>& pos, int reference, double gravity, double normal_std);

// Gyroscope of one IMU from the static means and the rotations.
struct Rotation {
  int from = 0, to = 0;  // indices into the used positions
  GyroRun run;
};
struct GyroFit {
  Eigen::Vector3d k, theta, bias;
  TriadStd std;
  std::vector<double> static_rms, static_normalized;  // per used position
  std::vector<double> rotation_rms, rotation_normalized;  // per rotation [rad]
  double sigma = 0.0;
};
struct EarthRate {
  double vertical = 0.0;    // modelled along the up direction [rad/s]
  double unmodelled = 0.0;  // horizontal part, per-axis sigma [rad/s]
};
GyroFit fitGyroscope(int imu, const std::vector<const StaticStats*>& pos, const std::vector<Eigen::Vector3d>& up,
                     const std::vector<Rotation>& rotations, double accel_direction_sigma, double arw,
                     const EarthRate& earth);

double median(std::vector<double> v);

}  // namespace imanav::calibration::detail
