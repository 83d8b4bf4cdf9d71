#pragma once
// Loosely coupled GNSS/INS error-state filter: 9 states (eq. 2, process
// eq. 3), 6 states without attitude (eqs. 24-25), or the 9 with the sensor
// error states (15: gyro and accelerometer biases; 21: and their scale
// factors; nav/error_model.hpp), GNSS velocity + position measurement (eq. 26):
//   Z = [V_nom - V_gps, (L_nom - L_gps)(R_M+h), (lambda_nom - lambda_gps)(R_N+h)cos L, h_nom - h_gps]
//   H = [0 | diag(1,1,1,R_M+h,(R_N+h)cos L,1)]  (attitude columns only with 9 states)
// about the antenna: with a lever arm l (body frame) the nominal is moved by
// C_b^n l (position) and C_b^n (w_ib^b x l) (velocity), and H gains the
// attitude columns [(C_b^n l) x] (position) and [(C_b^n (w x l)) x]
// (velocity) and, with sensor states, the gyro columns -C_b^n [l x] (diag w).
// with the chi-square innovation gate of GnssGate before the update. Used as the
// joint filter of layer 3 and, with 9 states, as the GPS-aided single-IMU and
// virtual-IMU baselines. Closed loop: clearError() after feeding the error back.
#include <memory>

#include "imanav/filters/filter.hpp"
#include "imanav/filters/models.hpp"
#include "imanav/fusion/decisions.hpp"
#include "imanav/fusion/error_process_model.hpp"
#include "imanav/fusion/gnss_gate.hpp"
#include "imanav/fusion/nav_difference.hpp"
#include "imanav/fusion/pending_fix.hpp"
#include "imanav/fusion/process_noise.hpp"
#include "imanav/fusion/sensor_states.hpp"

namespace imanav::fusion {

struct GnssInsConfig {
  bool estimate_attitude = true;  // 9 states (eq. 2) | 6 states (eq. 24)
  SensorStateConfig sensors;      // with attitude only: 15 or 21 states
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();  // IMU to GNSS antenna, body frame (R F U) [m]
  ProcessNoise noise;
  // 6 states only: the unestimated attitude error drives the velocity error
  // through -phi x f (eq. 3); it is folded into the velocity PSD as
  // g^2 * gyro_psd * attitude_window.
  double attitude_window = 100.0;  // s
  Eigen::Vector3d initial_attitude_sigma{1.745e-3, 1.745e-3, 8.727e-3};  // rad (0.1, 0.1, 0.5 deg)
  double initial_velocity_sigma = 0.1;                                    // m/s
  Eigen::Vector3d initial_position_sigma{1.0, 1.0, 1.0};                  // m E N U
  // The chi-square innovation gate (gnss_gate.hpp): armed after
  // gate.arm_after accepted fixes, re-opened after gate.reopen_after
  // consecutive gated fixes (e.g. after a GNSS outage, when the covariance
  // has not grown as fast as the real drift) with P raised to the fix.
  GnssGateConfig gate;
  bool use_velocity = true;  // GNSS velocity rows (if the fix has them)
  // A covariance raised by the gate (scale) keeps every attitude sigma at or
  // below this bound (or at its value before the raise, if larger): the error
  // model of eq. 3 is a small-angle one, and a heading sigma of tens of
  // degrees lets a sigma-point filter turn the heading by whole radians.
  double max_raised_attitude_sigma = 0.0873;  // rad (5 deg)
  // The covariance is propagated over intervals of at least this length
  // (0: at every predict()): the IMU steps of an interval are joined into one
  // step of eq. (6) about the nominal at its ends with the interval's mean
  // specific force and rate. Any update first completes the interval.
  double propagation_interval = 0.0;  // s
};

// 1-sigma uncertainty of an initial state (e.g. of an alignment), E N U.
struct InitialUncertainty {
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();  // rad (tilts about E, N, U)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
};

class GnssInsFilter {
 public:
  GnssInsFilter(const GnssInsConfig& config, std::unique_ptr<filters::Filter> filter);

  const GnssInsConfig& config() const { return config_; }
  int dim() const { return dim_; }

  // X(0) = 0, P(0) from the config at llh (eq. 8); the sensor states' from config().sensors.
  filters::FilterStatus reset(const Eigen::Vector3d& llh);
  // X(0) = 0, P(0) from the given 1-sigma uncertainty at llh.
  filters::FilterStatus reset(const Eigen::Vector3d& llh, const InitialUncertainty& sigma);

  // One IMU step of the error state (eqs. 3, 6) about the nominal solution
  // from `start` to `end` with the step's compensated sample, or part of a
  // propagation interval (config().propagation_interval): then the step is
  // carried out when the interval is full, or at completePrediction().
  filters::FilterStatus predict(const nav::NavState& start, const nav::NavState& end,
                                const nav::ImuMeasurement& sample, double dt);
  // Propagates over the IMU steps given since the last propagation (nothing
  // if none). update() and updateLinear() call it first; the accessors below
  // report the state and covariance of the last propagation.
  filters::FilterStatus completePrediction();

  // eq. (26) update about `nominal` (the solution the error refers to), at
  // its epoch: a fix stamped before it is carried to it (fixAtEpoch).
  // w_ib_b: the compensated angular rate there (the lever arm's velocity).
  GnssDecision update(const nav::NavState& nominal, const nav::GnssMeasurement& fix,
                      const Eigen::Vector3d& w_ib_b = Eigen::Vector3d::Zero());

  // A linear measurement z = H X + v, v ~ N(0, R), of this error state (the
  // vehicle constraints of vehicle_constraints.hpp), without a gate. A failed
  // update keeps the state and covariance and says why.
  filters::FilterStatus updateLinear(const filters::MeasJacobian& H, const filters::MeasVector& z,
                                     const filters::MeasMatrix& R);

  // Error estimate as 9 states (attitude zero with 6 states).
  Vector9d error() const;
  // The sensor states' estimate (zero without them), to be added to the
  // SensorCorrection in use before clearError().
  SensorCorrection sensorError() const;
  int sensorStates() const { return dim_ > 9 ? dim_ - 9 : 0; }
  filters::StateMatrix covariance() const { return filter_->covariance(); }
  // Covariance expanded to the 9-state layout (attitude rows zero with 6 states).
  Matrix9d covariance9() const;
  // Closed-loop reset X = 0 (covariance kept).
  filters::FilterStatus clearError();
  const filters::Filter& filter() const { return *filter_; }
  const GnssGate& gate() const { return gate_; }

 private:
  GnssDecision updateAtEpoch(const nav::NavState& nominal, const nav::GnssMeasurement& fix,
                             const Eigen::Vector3d& w_ib_b);
  void boundAttitude(const filters::StateMatrix& before, filters::StateMatrix& raised) const;
  filters::FilterStatus propagate(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end, double dt);

  // IMU steps given to predict() and not yet propagated.
  struct PendingInterval {
    bool active = false;
    nav::NavState start, end;
    Eigen::Vector3d f_dt = Eigen::Vector3d::Zero();  // sum of f_b dt
    Eigen::Vector3d w_dt = Eigen::Vector3d::Zero();  // sum of w_ib_b dt
    double dt = 0.0;
  };

  GnssInsConfig config_;
  int dim_;
  std::unique_ptr<filters::Filter> filter_;
  ErrorProcessModel process_;
  filters::LinearMeasurementModel measurement_;
  filters::StateVector qc_;
  GnssGate gate_;
  PendingInterval pending_;
};

}  // namespace imanav::fusion
