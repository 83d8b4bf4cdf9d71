#pragma once
// Initial alignment of a strapdown INS from its own data, for recordings that
// carry no initial state (docs/fusion.md, "Initialisation without truth"):
//  1. Static levelling: while the IMU is at rest (blocks of block_s seconds
//     from the first sample on whose accelerometer-norm and gyro spreads, and
//     whose mean's departure from the static mean so far, stay below the
//     thresholds), the mean specific force f_b = C_n^b (0, 0, g)
//     gives pitch = atan2(f_y, hypot(f_x, f_z)) and roll = atan2(-f_x, f_z)
//     (eq. 4 convention, RFU body, ENU), and the mean angular rate minus the
//     vertical Earth rate Omega sin(L) f_b / |f_b| gives the gyro bias (the
//     horizontal Earth rate, Omega cos(L) < 15 deg/h, stays in it: its
//     direction needs the heading).
//  2. Attitude carried from the end of the static period by the gyros (bias
//     removed): roll and pitch do not depend on the unknown initial yaw.
//  3. Heading once moving: at the first valid GNSS fix whose horizontal
//     speed (the fix's velocity, or the difference of two fixes) reaches
//     heading_speed, yaw = atan2(v_E, v_N): the IMU's forward axis along the
//     track, as on a car; without a static period also pitch from the climb
//     angle and roll 0. Position and velocity are the fix's.
// Done at that fix; state() is then valid at the time of the last IMU sample
// not after the fix, with the 1-sigma uncertainties of what was done.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/nav/types.hpp"

namespace imanav::nav {

struct AlignmentConfig {
  double block_s = 1.0;                  // static detection block [s]
  double min_static_s = 2.0;             // static time needed for levelling [s]
  double accel_spread = 0.15;            // max std of |f| in a static block [m/s^2]
  double gyro_spread = 0.01745;          // max std of each gyro axis in a static block [rad/s] (1 deg/s)
  double heading_speed = 3.0;            // GNSS horizontal speed for the heading [m/s]
  bool estimate_gyro_bias = true;        // from the static period
  double yaw_sigma_floor = 0.0349;       // yaw 1 sigma at least (sideslip, mounting) [rad] (2 deg)
  double unlevelled_tilt_sigma = 0.0524; // roll/pitch 1 sigma without levelling [rad] (3 deg)
  double accel_bias_sigma = 0.1;         // uncalibrated accelerometer bias, tilts the levelling by b/g [m/s^2]
  double min_velocity_sigma = 0.05;      // floor of the initial velocity 1 sigma [m/s]
  double min_position_sigma = 0.02;      // floor of the initial position 1 sigma [m]
  // A GNSS track velocity is used for the heading only when it agrees with
  // the previous fix's: they may differ by what the IMU allows, (max |f| + g
  // + track_accel_margin) times their time apart, plus 3 sigma of both. So
  // one wrong fix (a corrupt record, a multipath jump) cannot align the
  // filter at a wrong velocity or position; the fixes after it do.
  double track_accel_margin = 1.0;       // [m/s^2]
};

struct AlignmentResult {
  NavState state;                          // at the last IMU sample not after the heading fix
  Eigen::Vector3d attitude_sigma = Eigen::Vector3d::Zero();  // roll-, pitch-, yaw-like (E, N, U tilts) [rad]
  Eigen::Vector3d velocity_sigma = Eigen::Vector3d::Zero();  // E N U [m/s]
  Eigen::Vector3d position_sigma = Eigen::Vector3d::Zero();  // E N U [m]
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();       // estimated, to remove from the samples [rad/s]
  bool levelled = false;                   // roll, pitch from a static period
  Timestamp static_start = 0, static_end = 0;
  Timestamp heading_fix_time = 0;
  int inconsistent_fixes = 0;              // skipped: their track disagreed with the previous fix's
  std::string summary;                     // what was done, for the log
};

// The alignment's position is the fixes', i.e. the GNSS antenna's: the same
// result at the IMU, lever_arm (IMU to antenna, body frame R F U [m]) removed.
AlignmentResult atImu(AlignmentResult at_antenna, const Eigen::Vector3d& lever_arm);

class InitialAlignment {
 public:
  explicit InitialAlignment(AlignmentConfig config = {});

  // Samples and fixes in time order (fixes may fall between IMU epochs).
  void addImu(const ImuMeasurement& m);
  void addGnss(const GnssMeasurement& fix);

  bool done() const { return result_.has_value(); }
  const AlignmentResult& result() const { return *result_; }  // only when done()
  // The gyro bias to remove, once the static period is over (zero before).
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  // What it has seen, for the error when it never completes: "it saw 6000
  // IMU samples (0.01-60 s) and 29 GNSS fixes (0.0037-7 s), the fastest track 0.02 m/s".
  std::string progress() const;

 private:
  struct Block {
    int count = 0;
    Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), w_sum = Eigen::Vector3d::Zero(), w_sq = Eigen::Vector3d::Zero();
    double norm_sum = 0.0, norm_sq = 0.0;
    Timestamp start = 0;
  };
  bool blockIsStatic() const;
  void addToBlock(const ImuMeasurement& m);
  void closeStaticPeriod();
  void propagate(const ImuMeasurement& m, double dt);
  void finish(const GnssMeasurement& fix, const Eigen::Vector3d& vel_enu, const Eigen::Vector3d& vel_sigma);
  // The GNSS velocity at a fix: reported, or differenced from the previous fix.
  struct TrackPoint {
    Timestamp t = 0;  // of the velocity: the fix's, or the middle of a differenced interval
    Eigen::Vector3d vel = Eigen::Vector3d::Zero(), vel_sigma = Eigen::Vector3d::Zero();
  };
  bool agreesWithPrevious(const GnssMeasurement& fix, const TrackPoint& track) const;

  AlignmentConfig config_;
  Block block_;
  std::vector<ImuMeasurement> block_samples_;  // the open block, integrated if it turns out to be moving
  bool static_open_ = true;  // still in the static start
  int static_count_ = 0;
  Eigen::Vector3d static_f_ = Eigen::Vector3d::Zero(), static_w_ = Eigen::Vector3d::Zero();
  Timestamp static_start_ = 0, static_end_ = 0;
  bool levelled_ = false;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_level_ = Eigen::Quaterniond::Identity();  // C_b^n with yaw 0, carried by the gyros
  double tilt_sigma_ = 0.0;
  ImuMeasurement last_imu_;
  bool has_imu_ = false;
  std::optional<GnssMeasurement> previous_fix_;
  std::optional<TrackPoint> previous_track_;  // of previous_fix_
  double max_f_since_fix_ = 0.0;              // max |f| of the samples since previous_fix_ [m/s^2]
  double max_f_before_fix_ = 0.0;             // ... in the interval before it
  int inconsistent_fixes_ = 0;
  std::size_t imu_samples_ = 0, fixes_ = 0;
  Timestamp first_imu_t_ = 0, first_fix_t_ = 0, last_fix_t_ = 0;
  double fastest_track_ = 0.0;  // horizontal speed of the fastest track seen [m/s]
  std::optional<AlignmentResult> result_;
};

}  // namespace imanav::nav
