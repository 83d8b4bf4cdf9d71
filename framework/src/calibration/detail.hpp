#pragma once
// Internal pieces of the calibrator (not installed).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "imanav/calibration/calibrator.hpp"

namespace imanav::calibration::detail {

// Weighted nonlinear least squares: minimise |r(x)|^2 (r already whitened)
// with Eigen's Levenberg-Marquardt, J by central differences at the solution,
// H = J^T J. Uncertainties (docs/calibration.md, "Uncertainties"):
//  - std: s^2 H^-1, s^2 = |r|^2 / (m - n) (the fit quality); with a layout,
//    one s_g^2 per residual group (|r_g|^2 over the group's redundancy, the
//    sum of 1 - leverage) and H^-1 (sum_g s_g^2 J_g^T J_g) H^-1;
//  - serial_std (layout): errors correlated in time across positions (bias
//    drift) allowed for, the larger of std and the Newey-West
//    (heteroscedasticity- and autocorrelation-consistent) sandwich
//    H^-1 S H^-1 over the per-position scores g_p = J_p^T r_p with Bartlett
//    weights up to `lags` positions apart, times m / (m - n). The one for
//    scale factors and angles: the drift, correlated with the changing
//    orientation, moves them;
//  - short_std (layout): as std with s_g^2 from the successive differences
//    of each residual series across positions (insensitive to a slow drift).
//    The one for biases: a bias is the session's mean, the drift about it is
//    no error of it.
// Without a layout all three are std.
struct LsqResult {
  Eigen::VectorXd x;
  Eigen::VectorXd std, serial_std, short_std;  // 1-sigma per parameter
  double sigma2 = 0.0;
  bool converged = false;
};
// Per residual: epoch = the static position it belongs to in time order (-1:
// independent errors); group = its variance group (0, 1, ...). A series is
// the residuals of one group at the same place in consecutive positions' blocks.
struct ResidualLayout {
  std::vector<int> epoch, group;
  int lags = 1;
};
using Residuals = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;
LsqResult solveLsq(int residual_count, const Residuals& f, const Eigen::VectorXd& x0,
                   const ResidualLayout* layout = nullptr);
// The lags of the sandwich for a session of `positions` static positions.
int serialLags(int positions);

// Per static segment and IMU: means and white-noise sigmas.
struct StaticStats {
  int segment = 0;
  std::vector<Eigen::Vector3d> accel, gyro;        // means per IMU
  std::vector<double> accel_sigma, gyro_sigma;     // per-sample sigma (from first differences)
  std::vector<int> samples;
  double time = 0.0;  // mid-time of the segment [s]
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
// mounting: per IMU its coarse rotation R (mounting.hpp); the model of IMU j
// is diag(k)(I - [theta x]) R_j in its raw axes (eq. 1).
// drift: each triad's bias also drifts linearly in time over the session
// (b_j + d_j (t_p - mean t), d_j estimated, b_j the session's mean bias).
AccelFit fitAccelerometers(const std::vector<const StaticStats*>& pos, int reference, double gravity, double normal_std,
                           const std::vector<Eigen::Matrix3d>& mounting, bool drift);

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
// Earth rate seen by the static gyroscopes. With the latitude known, the
// horizontal part is modelled too: its heading is one unknown angle per chain
// of positions joined by rotations (the gyro carries it from one position to
// the next). Without it, the earth rate enters as noise of the static means.
struct EarthRate {
  bool known = false;       // latitude given
  double vertical = 0.0;    // along the up direction [rad/s]
  double horizontal = 0.0;  // magnitude of the horizontal part [rad/s] (known)
  double unmodelled = 0.0;  // per-axis sigma when not known [rad/s]
};
GyroFit fitGyroscope(int imu, const std::vector<const StaticStats*>& pos, const std::vector<Eigen::Vector3d>& up,
                     const std::vector<Rotation>& rotations, double accel_direction_sigma, double arw,
                     const EarthRate& earth, const Eigen::Matrix3d& mounting);

double median(std::vector<double> v);

}  // namespace imanav::calibration::detail
