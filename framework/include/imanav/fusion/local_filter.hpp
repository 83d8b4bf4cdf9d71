#pragma once
// Layer 1, the distributed filtering layer (sec. II.B): the local filter of
// IMU s != reference.
//
// State (eq. 2): X_s = [phi, dV, dL, dlambda, dh] of IMU s's solution
// RELATIVE TO THE REFERENCE IMU's solution (X_s = nav_s minus nav_ref in the
// eq.-2 convention). This is what eq. (7) can observe: Z_s compares IMU s with
// the reference, so the absolute error of either is not observable from it
// (docs/paper-mapping.md). Process model eq. (3) (nav::errorDynamics) about
// IMU s's own trajectory, Heun step eq. (6); measurement eq. (7):
//   Z_s = H_s (nav_s minus nav_ref),  H_s = diag(1,1,1,1,1,1,R_M+h,(R_N+h)cos L,1)
// (the printed Z_s = ref - s has the opposite sign of eq. 2's error
// definition combined with eq. 22's subtraction; see docs/paper-mapping.md).
// With sensor states (not in the paper) X_s also holds the RELATIVE biases
// (IMU s's minus the reference's; nav/error_model.hpp): an uncalibrated
// array's IMUs differ by their turn-on biases, which would otherwise drive
// the innovations, and with them the fault detector, out of their bounds.
#include <memory>

#include "imanav/filters/filter.hpp"
#include "imanav/filters/models.hpp"
#include "imanav/fusion/error_process_model.hpp"
#include "imanav/fusion/sensor_states.hpp"
#include "imanav/fusion/nav_difference.hpp"
#include "imanav/fusion/process_noise.hpp"

namespace imanav::fusion {

struct LocalFilterConfig {
  ProcessNoise noise;                  // PSD of the relative error (both IMUs)
  double attitude_sigma = 1e-6;        // R_s: attitude difference [rad]
  double velocity_sigma = 1e-5;        // R_s: velocity difference [m/s]
  double position_sigma = 1e-4;        // R_s: position difference [m]
  double initial_attitude_sigma = 1e-6;  // P_s(0) (eq. 8): the IMUs start aligned
  double initial_velocity_sigma = 1e-5;
  double initial_position_sigma = 1e-4;
  // Relative sensor states (kNone: the paper's 9); model and initial sigmas
  // of the DIFFERENCE of two IMUs (LocalLayer fills model and noise).
  SensorStateConfig sensors;
};

struct LocalUpdate {
  filters::FilterStatus status;
  double nis = 0.0;
};

class LocalFilter {
 public:
  LocalFilter(int imu_index, const LocalFilterConfig& config, std::unique_ptr<filters::Filter> filter);

  int imuIndex() const { return imu_; }

  // X_s(0) = x0 (default 0), P_s(0) from the config at llh (eq. 8). Also the
  // closed-loop reset after the IMU solutions are re-centred, and the restart
  // against a new reference (x0 = the measured relative error).
  filters::FilterStatus reset(const Eigen::Vector3d& llh, const Vector9d& x0 = Vector9d::Zero());

  // Closed loop, the IMU solutions re-centred: the relative navigation error
  // restarts at 0 with P_s(0); relative sensor states keep their estimate
  // and covariance (the IMUs' biases did not change). Without sensor states,
  // reset(llh).
  filters::FilterStatus recentre(const Eigen::Vector3d& llh);

  // Eqs. (9)-(12) (or the injected filter's equivalent) over dt.
  filters::FilterStatus predict(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end, double dt);

  // Eqs. (13)-(20) with Z_s of eq. (7).
  LocalUpdate update(const nav::NavState& nav_s, const nav::NavState& nav_ref);

  // X_s hat (9 navigation states).
  Vector9d estimate() const;
  // The relative sensor states' estimate (zero without them).
  SensorCorrection sensorEstimate() const;
  int dim() const { return dim_; }
  filters::StateMatrix covariance() const { return filter_->covariance(); }
  const Vector9d& lastMeasurement() const { return z_; }
  const filters::Filter& filter() const { return *filter_; }

 private:
  int imu_;
  LocalFilterConfig config_;
  int dim_;
  std::unique_ptr<filters::Filter> filter_;
  ErrorProcessModel process_;
  filters::DiagonalMeasurementModel measurement_;  // H_s of eq. (7) is diagonal
  filters::LinearMeasurementModel measurement_sensors_;  // [H_s | 0] with sensor states
  filters::MeasMatrix r_;
  filters::StateVector qc_;
  Vector9d z_ = Vector9d::Zero();
};

}  // namespace imanav::fusion
