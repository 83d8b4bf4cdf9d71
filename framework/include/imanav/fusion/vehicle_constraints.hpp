#pragma once
// Vehicle constraints as optional pseudo-measurements of the GNSS/INS error
// state (GnssInsFilter; X = [phi, dV, dL dlambda dh, sensor states], every
// error computed minus true, C_b^n,est = (I - [phi x]) C_b^n):
//  - ZUPT, zero-velocity update on a detected standstill: the true velocity
//    is 0, so z = V^n_est - 0 = dV, H = [0 | I_3 | 0], R = sigma_zupt^2 I_3;
//  - NHC, the non-holonomic constraint of a car: the velocity of the
//    constraint point in the vehicle frame v (R F U like the body frame) has
//    no lateral (x) and no vertical (z) component:
//      v^v = C_b^v (C_n^b V^n + w_ib^b x l)
//      z   = [v^v_x, v^v_z]_est - 0
//      H   = S [ -C_b^v C_n^b [V^n x] | C_b^v C_n^b | 0 | -C_b^v [l x] | 0 | -C_b^v [l x] diag(w) | 0 ]
//    (S selects rows x and z; the gyro columns with a lever arm and sensor states only),
//    from (C_b^n,est)^T = C_n^b (I + [phi x]) and [phi x] V = -[V x] phi;
//    the compensated rate w = w_true + eps + diag(w) dK_G as in eq. (26)'s
//    lever-arm terms. R = sigma_nhc^2 I_2.
// C_b^v is the IMU's mounting rotation in the vehicle: [roll, pitch, yaw] of
// the body frame relative to the vehicle frame in eq. (4)'s convention
// (C_b^v = dcmFromEuler(mounting); yaw clockwise from the vehicle's forward).
// Everything is fixed-size: no allocation per step.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "imanav/filters/status.hpp"
#include "imanav/filters/types.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/time.hpp"

namespace imanav::fusion {

// Standstill from the IMU alone: over a sliding window of `window` seconds
//   std(|f|) <= accel_std_max, |mean(|f|) - g| <= accel_mean_tolerance,
//   rms(|w|) <= gyro_rms_max.
// Defaults for a car with a MEMS IMU: a standstill has the sensor noise only
// (std(|f|) ~ 0.01-0.03 m/s^2 at 100 Hz), driving adds road and engine
// vibration of tenths of m/s^2; the mean test leaves room for tens of mg of
// accelerometer bias; the gyro bound for a few hundred deg/h of gyro bias.
// A missed standstill costs little, a false one (a ZUPT while moving) a lot:
// the defaults are strict.
struct StandstillConfig {
  double window = 1.0;                 // s
  double accel_std_max = 0.05;         // m/s^2
  double accel_mean_tolerance = 0.2;   // m/s^2
  double gyro_rms_max = 8.7266e-3;     // rad/s (0.5 deg/s)
  int max_samples = 4096;              // window capacity (allocated once): window x IMU rate must fit
};

class StandstillDetector {
 public:
  explicit StandstillDetector(const StandstillConfig& config);

  // Adds one sample (VehicleConstraints: the specific force before, the rate
  // after the sensor correction); gravity: the local normal gravity [m/s^2].
  // Returns whether the window ending at it is a standstill.
  bool add(const nav::ImuMeasurement& m, double gravity);
  bool standstill() const { return standstill_; }
  void reset();

  // Statistics of the last full window (0 before one).
  double accelStd() const { return accel_std_; }
  double accelMeanDeviation() const { return accel_mean_dev_; }
  double gyroRms() const { return gyro_rms_; }
  const StandstillConfig& config() const { return config_; }

 private:
  struct Sample {
    Timestamp t;
    double accel_norm;
    double gyro_norm2;
  };
  const Sample& at(int i) const { return buffer_[static_cast<std::size_t>((head_ + i) % capacity_)]; }

  StandstillConfig config_;
  int capacity_;
  std::vector<Sample> buffer_;  // ring buffer, sized at construction
  int head_ = 0, size_ = 0;
  bool standstill_ = false;
  double accel_std_ = 0.0, accel_mean_dev_ = 0.0, gyro_rms_ = 0.0;
};

struct VehicleConstraintsConfig {
  // ZUPT (3 rows) while the detector reports a standstill and the nominal
  // speed is below zupt_max_speed (a guard against a smooth constant-speed
  // drive that looks static to the IMU), at most every zupt_period.
  bool zupt = false;
  StandstillConfig standstill;
  double zupt_velocity_sigma = 0.02;  // m/s
  double zupt_period = 0.1;           // s
  double zupt_max_speed = 1.0;        // m/s
  // NHC (2 rows) every nhc_period while the nominal speed is above
  // nhc_min_speed and the rate norm below nhc_max_turn_rate (tyre slip).
  bool nhc = false;
  double nhc_sigma = 0.1;            // m/s
  double nhc_period = 0.2;           // s
  double nhc_min_speed = 1.0;        // m/s
  double nhc_max_turn_rate = 0.349;  // rad/s (20 deg/s)
  nav::EulerAngles mounting{};       // IMU body frame in the vehicle frame (roll, pitch, yaw)
  Eigen::Vector3d nhc_lever_arm = Eigen::Vector3d::Zero();  // IMU to the constraint point, body frame [m]

  // Chi-square gates on the innovation nu = z - H X, S = H P H^T + R: an
  // update with NIS = nu^T S^-1 nu above the chi2(m) quantile of the
  // probability is rejected (0: no gate). ZUPT: on by default, a standstill
  // detected late while starting to move is rejected (the velocity is well
  // known then). NHC: off by default, its innovation grows with the attitude
  // error of a long outage, where the constraint is needed most and where a
  // filter without sensor states underestimates P.
  double zupt_gate_probability = 0.9999;
  double nhc_gate_probability = 0.0;

  bool any() const { return zupt || nhc; }
};

// z, H, R of one constraint (m rows).
struct ConstraintMeasurement {
  filters::MeasVector z;
  filters::MeasJacobian H;
  filters::MeasMatrix R;
};

// ZUPT about `nominal` for a `dim`-state GnssInsFilter (6, 9, 15 or 21).
void zuptMeasurement(const nav::NavState& nominal, int dim, double sigma, ConstraintMeasurement& out);

// The constraint point's velocity in the vehicle frame (v^v above).
Eigen::Vector3d vehicleVelocity(const nav::NavState& nominal, const Eigen::Vector3d& w_ib_b,
                                const Eigen::Matrix3d& c_bv, const Eigen::Vector3d& lever_arm);

// NHC about `nominal` (w_ib_b: the compensated rate there) for dim >= 9.
void nhcMeasurement(const nav::NavState& nominal, const Eigen::Vector3d& w_ib_b, const Eigen::Matrix3d& c_bv,
                    const Eigen::Vector3d& lever_arm, int dim, double sigma, ConstraintMeasurement& out);

struct VehicleConstraintCounts {
  std::uint64_t zupt_updates = 0, nhc_updates = 0;
  std::uint64_t zupt_gated = 0, nhc_gated = 0;  // rejected by the gate
  std::uint64_t failed_updates = 0;   // a filter error (the state kept)
  std::uint64_t standstills = 0;      // standstill periods with ZUPT
};

// What one epoch did.
struct VehicleConstraintStep {
  bool zupt = false, nhc = false;     // an update was applied (error to feed back)
  bool standstill_started = false;    // ZUPT switched on at this epoch
  bool standstill_ended = false;      // and off
  bool gated = false;                 // an update was rejected by the gate (nis)
  double nis = 0.0;                   // of the last update tried
  bool failed = false;                // an update failed; status says why
  filters::FilterStatus status;
  Timestamp t = 0;
  bool applied() const { return zupt || nhc; }
};

// The constraints of one GnssInsFilter: detector, schedule and counts.
class VehicleConstraints {
 public:
  // Throws std::invalid_argument on a bad config, or NHC with fewer than 9 states.
  VehicleConstraints(const VehicleConstraintsConfig& config, int state_dim);

  // After the predict to `nominal`'s epoch; m: the compensated sample of it
  // (the sensor correction removed), raw_accel: its specific force before
  // the sensor correction, for the detector (a bias estimate that converges
  // within the window would raise std(|f|)). Applies what is due to `filter`;
  // the caller feeds the error back (when step.applied()) and clears it.
  VehicleConstraintStep apply(GnssInsFilter& filter, const nav::NavState& nominal, const nav::ImuMeasurement& m,
                              const Eigen::Vector3d& raw_accel);
  void reset();

  const VehicleConstraintsConfig& config() const { return config_; }
  const VehicleConstraintCounts& counts() const { return counts_; }
  bool zuptActive() const { return zupt_active_; }
  const StandstillDetector& detector() const { return detector_; }

 private:
  // Whether `period` has passed since the last update (or there was none).
  static bool due(Timestamp t, const std::optional<Timestamp>& last, double period);
  // Gate and update with meas_; true when applied.
  bool update(GnssInsFilter& filter, double threshold, VehicleConstraintStep& step, std::uint64_t& count,
              std::uint64_t& gated);

  VehicleConstraintsConfig config_;
  int dim_;
  Eigen::Matrix3d c_bv_;
  StandstillDetector detector_;
  ConstraintMeasurement meas_;
  double zupt_threshold_, nhc_threshold_;  // chi2(3), chi2(2) of the gate probabilities (infinite: no gate)
  VehicleConstraintCounts counts_;
  bool zupt_active_ = false;
  std::optional<Timestamp> last_zupt_, last_nhc_;
};

}  // namespace imanav::fusion
