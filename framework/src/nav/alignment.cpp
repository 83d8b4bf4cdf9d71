#include "imanav/nav/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::nav {
namespace {

double spread(double sum, double sq, int n) {
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sq / n - mean * mean));
}

double seconds(Timestamp t) { return toSeconds(t); }

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

}  // namespace

InitialAlignment::InitialAlignment(AlignmentConfig config) : config_(config) { block_samples_.reserve(1024); }

bool InitialAlignment::blockIsStatic() const {
  const int n = block_.count;
  if (n < 2) return false;
  if (spread(block_.norm_sum, block_.norm_sq, n) > config_.accel_spread) return false;
  for (int i = 0; i < 3; ++i) {
    if (spread(block_.w_sum(i), block_.w_sq(i), n) > config_.gyro_spread) return false;
  }
  if (static_count_ == 0) return true;
  // A steady acceleration or turn barely spreads a block: it shifts its mean.
  const Eigen::Vector3d df = block_.f_sum / n - static_f_ / static_count_;
  const Eigen::Vector3d dw = block_.w_sum / n - static_w_ / static_count_;
  return df.norm() <= config_.accel_spread && dw.norm() <= config_.gyro_spread;
}

void InitialAlignment::addToBlock(const ImuMeasurement& m) {
  if (block_.count == 0) block_.start = m.t;
  ++block_.count;
  block_.f_sum += m.accel;
  block_.w_sum += m.gyro;
  block_.w_sq += m.gyro.cwiseProduct(m.gyro);
  const double norm = m.accel.norm();
  block_.norm_sum += norm;
  block_.norm_sq += norm * norm;
  block_samples_.push_back(m);
}

void InitialAlignment::closeStaticPeriod() {
  static_open_ = false;
  const double static_s = seconds(static_end_ - static_start_);
  if (static_count_ > 0 && static_s >= config_.min_static_s) {
    const Eigen::Vector3d f = static_f_ / static_count_;
    EulerAngles level;
    level.pitch = std::atan2(f.y(), std::hypot(f.x(), f.z()));
    level.roll = std::atan2(-f.x(), f.z());
    q_level_ = quatFromEuler(level);
    levelled_ = true;
    tilt_sigma_ = config_.accel_bias_sigma / std::max(f.norm(), 1.0);
    if (config_.estimate_gyro_bias) gyro_bias_ = static_w_ / static_count_;
  } else {
    tilt_sigma_ = config_.unlevelled_tilt_sigma;
  }
  // The open block moved: carry the attitude through it from its start.
  for (std::size_t k = 1; k < block_samples_.size(); ++k) {
    propagate(block_samples_[k], seconds(block_samples_[k].t - block_samples_[k - 1].t));
  }
  block_samples_.clear();
  block_ = Block{};
}

void InitialAlignment::propagate(const ImuMeasurement& m, double dt) {
  if (!(dt > 0.0)) return;
  q_level_ = (q_level_ * quatFromRotationVector((m.gyro - gyro_bias_) * dt)).normalized();
}

void InitialAlignment::addImu(const ImuMeasurement& m) {
  if (done()) return;
  if (imu_samples_++ == 0) first_imu_t_ = m.t;
  const double dt = has_imu_ ? seconds(m.t - last_imu_.t) : 0.0;
  if (static_open_) {
    addToBlock(m);
    if (seconds(m.t - block_.start) + dt >= config_.block_s) {
      if (blockIsStatic()) {
        if (static_count_ == 0) static_start_ = block_.start;
        static_count_ += block_.count;
        static_f_ += block_.f_sum;
        static_w_ += block_.w_sum;
        static_end_ = m.t;
        block_samples_.clear();
        block_ = Block{};
      } else {
        closeStaticPeriod();
      }
    }
  } else {
    propagate(m, dt);
  }
  last_imu_ = m;
  has_imu_ = true;
  max_f_since_fix_ = std::max(max_f_since_fix_, m.accel.norm());
}

bool InitialAlignment::agreesWithPrevious(const GnssMeasurement& fix, const TrackPoint& track) const {
  if (!previous_track_ || !previous_fix_) return false;
  constexpr double kMaxGravity = 9.84;  // m/s^2, at the poles and sea level, a little above
  const double accel =
      std::max(max_f_since_fix_, max_f_before_fix_) + kMaxGravity + config_.track_accel_margin;
  const double dt = std::abs(seconds(track.t - previous_track_->t));
  const double vel_sigma = std::hypot(track.vel_sigma.norm(), previous_track_->vel_sigma.norm());
  if ((track.vel - previous_track_->vel).norm() > accel * dt + 3.0 * vel_sigma) return false;
  if (!fix.has_velocity || !previous_fix_->has_velocity) return true;  // differenced: the positions agree
  // Reported velocities: the position must follow from the previous one.
  const double fix_dt = seconds(fix.t - previous_fix_->t);
  const Eigen::Vector3d moved = llhDeltaToEnu(previous_fix_->llh, fix.llh - previous_fix_->llh);
  const Eigen::Vector3d expected = 0.5 * (track.vel + previous_track_->vel) * fix_dt;
  const double pos_sigma = std::hypot(fix.pos_std_enu.norm(), previous_fix_->pos_std_enu.norm());
  return (moved - expected).norm() <= 0.5 * accel * fix_dt * fix_dt + 3.0 * (pos_sigma + vel_sigma * fix_dt);
}

void InitialAlignment::addGnss(const GnssMeasurement& fix) {
  if (done() || !fix.valid || !fix.llh.allFinite()) return;
  if (fixes_++ == 0) first_fix_t_ = fix.t;
  last_fix_t_ = fix.t;
  std::optional<TrackPoint> track;
  const double dt = previous_fix_ ? seconds(fix.t - previous_fix_->t) : 0.0;
  if (fix.has_velocity && fix.vel_enu.allFinite() && fix.vel_std_enu.allFinite()) {
    track = TrackPoint{fix.t, fix.vel_enu, fix.vel_std_enu};
  } else if (previous_fix_ && dt > 0.0 && dt <= 2.0) {
    const Eigen::Vector3d vel = llhDeltaToEnu(previous_fix_->llh, fix.llh - previous_fix_->llh) / dt;
    const Eigen::Vector3d vel_sigma = (fix.pos_std_enu.cwiseProduct(fix.pos_std_enu) +
                                       previous_fix_->pos_std_enu.cwiseProduct(previous_fix_->pos_std_enu))
                                          .cwiseSqrt() / dt;
    track = TrackPoint{previous_fix_->t + (fix.t - previous_fix_->t) / 2, vel, vel_sigma};
  }
  const bool checked = track && previous_track_;  // a track to compare with
  const bool consistent = checked && agreesWithPrevious(fix, *track);
  previous_fix_ = fix;
  previous_track_ = track;
  max_f_before_fix_ = max_f_since_fix_;
  max_f_since_fix_ = 0.0;
  if (track) fastest_track_ = std::max(fastest_track_, std::hypot(track->vel.x(), track->vel.y()));
  if (!track || !has_imu_ || std::hypot(track->vel.x(), track->vel.y()) < config_.heading_speed) return;
  if (!consistent) {
    if (checked) ++inconsistent_fixes_;
    return;
  }
  if (static_open_) closeStaticPeriod();  // moving straight at constant speed looks static to an IMU
  finish(fix, track->vel, track->vel_sigma);
}

void InitialAlignment::finish(const GnssMeasurement& fix, const Eigen::Vector3d& vel, const Eigen::Vector3d& vel_sigma) {
  AlignmentResult r;
  const double speed = std::hypot(vel.x(), vel.y());
  EulerAngles e = eulerFromQuat(q_level_);
  if (!levelled_) {
    e.pitch = std::atan2(vel.z(), speed);
    e.roll = 0.0;
  }
  e.yaw = std::atan2(vel.x(), vel.y());
  r.state.t = last_imu_.t;
  r.state.q_nb = quatFromEuler(e);
  r.state.vel_enu = vel;
  r.state.llh = fix.llh + enuToLlhDelta(fix.llh, vel * seconds(last_imu_.t - fix.t));
  const double horizontal_sigma = std::hypot(vel_sigma.x(), vel_sigma.y());
  r.attitude_sigma = Eigen::Vector3d(tilt_sigma_, tilt_sigma_, std::max(config_.yaw_sigma_floor, horizontal_sigma / speed));
  r.velocity_sigma = vel_sigma.cwiseMax(config_.min_velocity_sigma);
  r.position_sigma = fix.pos_std_enu.cwiseMax(config_.min_position_sigma);
  if (levelled_ && config_.estimate_gyro_bias) {
    // Remove the vertical Earth rate seen while static: Omega sin(L) along up.
    const Eigen::Vector3d up_b = (static_f_ / static_count_).normalized();
    gyro_bias_ -= earthRateEnu(fix.llh.x()).z() * up_b;
  }
  r.gyro_bias = gyro_bias_;
  r.levelled = levelled_;
  r.static_start = static_start_;
  r.static_end = static_end_;
  r.heading_fix_time = fix.t;
  r.inconsistent_fixes = inconsistent_fixes_;
  char text[512];
  if (levelled_) {
    std::snprintf(text, sizeof text,
                  "aligned at %.3f s: levelled on the static period %.3f-%.3f s (roll %.2f deg, pitch %.2f deg, "
                  "gyro bias %.1f %.1f %.1f deg/h), heading %.2f deg from the GNSS track at %.1f m/s",
                  seconds(r.state.t), seconds(static_start_), seconds(static_end_), e.roll * kRadToDeg,
                  e.pitch * kRadToDeg, gyro_bias_.x() * kRadToDeg * 3600, gyro_bias_.y() * kRadToDeg * 3600,
                  gyro_bias_.z() * kRadToDeg * 3600, e.yaw * kRadToDeg, speed);
  } else {
    std::snprintf(text, sizeof text,
                  "aligned at %.3f s without a static period: roll 0, pitch %.2f deg from the climb angle, heading "
                  "%.2f deg from the GNSS track at %.1f m/s (tilt sigma %.1f deg)",
                  seconds(r.state.t), e.pitch * kRadToDeg, e.yaw * kRadToDeg, speed, tilt_sigma_ * kRadToDeg);
  }
  r.summary = text;
  if (inconsistent_fixes_ > 0) {
    std::snprintf(text, sizeof text, "; %d earlier fixes skipped: their track disagreed with the fix before",
                  inconsistent_fixes_);
    r.summary += text;
  }
  result_ = std::move(r);
}

std::string InitialAlignment::progress() const {
  char text[320];
  if (imu_samples_ == 0) {
    std::snprintf(text, sizeof text, "it saw no IMU sample and %zu valid GNSS fixes", fixes_);
  } else {
    std::snprintf(text, sizeof text,
                  "it saw %zu IMU samples (%.9g-%.9g s) and %zu valid GNSS fixes (%.9g-%.9g s), the fastest track "
                  "%.3g m/s",
                  imu_samples_, seconds(first_imu_t_), seconds(last_imu_.t), fixes_, seconds(first_fix_t_),
                  seconds(last_fix_t_), fastest_track_);
  }
  std::string out = text;
  if (inconsistent_fixes_ > 0)
    out += "; " + std::to_string(inconsistent_fixes_) + " fast enough disagreed with the fix before";
  return out;
}

AlignmentResult atImu(AlignmentResult r, const Eigen::Vector3d& lever_arm) {
  r.state.llh -= enuToLlhDelta(r.state.llh, r.state.q_nb.toRotationMatrix() * lever_arm);
  return r;
}

}  // namespace imanav::nav
