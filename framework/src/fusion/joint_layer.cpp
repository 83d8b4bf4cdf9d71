#include "imanav/fusion/joint_layer.hpp"

#include <stdexcept>

#include "imanav/fusion/decisions.hpp"
#include "imanav/fusion/process_noise.hpp"

namespace imanav::fusion {
namespace {

GnssInsConfig withNoise(const JointLayerConfig& c) {
  if (c.imu_count < 1 || c.imu_count > kMaxImus) throw std::invalid_argument("JointLayer: imu_count must be in [1, 64]");
  if (!(c.recentre_period > 0.0)) throw std::invalid_argument("JointLayer: recentre_period must be > 0");
  GnssInsConfig g = c.filter;
  if (g.sensors.states == SensorStates::kNone) {
    g.noise = processNoiseFrom(c.imu_noise, c.bias_window, 1.0 / c.imu_count);  // the mean of S + 1 IMUs
  } else {
    if (!g.estimate_attitude) throw std::invalid_argument("JointLayer: sensor error states need the 9-state joint filter");
    if (!c.closed_loop) throw std::invalid_argument("JointLayer: sensor error states need the closed loop");
    g.noise = processNoiseWithSensorStates(c.imu_noise, g.sensors.scale_noise, 1.0 / c.imu_count);
    g.sensors.model = sensorStateModel(c.imu_noise);
  }
  return g;
}

}  // namespace

nav::ImuMeasurement meanSample(const nav::ImuMeasurement* samples, const bool* use, int n, int base) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    w += samples[i].gyro;
    f += samples[i].accel;
    ++count;
  }
  nav::ImuMeasurement m = samples[base];
  if (count > 0) {
    m.gyro = w / count;
    m.accel = f / count;
  }
  return m;
}

JointLayer::JointLayer(const JointLayerConfig& config, std::unique_ptr<filters::Filter> filter)
    : config_(config), filter_(withNoise(config), std::move(filter)) {}

void JointLayer::initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma) {
  if (sigma) {
    filter_.reset(initial.llh, *sigma);  // eq. (8)
  } else {
    filter_.reset(initial.llh);  // eq. (8)
  }
  prev_nominal_ = initial;
  last_recentre_ = initial.t;
  pending_.clear();
  accepted_ = rejected_ = recentres_ = 0;
}

filters::FilterStatus JointLayer::predict(const nav::NavState& y_star_ima, const nav::ImuMeasurement& mean_sample,
                                          double dt) {
  const filters::FilterStatus s =
      filter_.predict(prev_nominal_, y_star_ima, mean_sample, dt);  // eq. (25)
  prev_nominal_ = y_star_ima;
  last_rate_ = mean_sample.gyro;
  return s;
}

GnssDecision JointLayer::update(const nav::NavState& y_star_ima, const nav::GnssMeasurement& fix) {
  const GnssDecision d = filter_.update(y_star_ima, fix, last_rate_);  // eq. (26)
  if (d.verdict == GnssVerdict::kAccepted) {
    ++accepted_;
  } else {
    ++rejected_;
  }
  return d;
}

nav::NavState JointLayer::output(const nav::NavState& y_star_ima, const nav::NavState& y_ima_hat, Timestamp t) const {
  nav::NavState y = filter_.output(y_star_ima, y_ima_hat);  // eqs. (27)-(28)
  y.t = t;
  return y;
}

JointStep JointLayer::step(const nav::NavState& y_star_ima, const nav::NavState& y_ima_hat,
                           const nav::ImuMeasurement& mean_sample, double dt) {
  const Timestamp t = y_star_ima.t;
  JointStep r;
  predict(y_star_ima, mean_sample, dt);
  if (const nav::GnssMeasurement* fix = pending_.takeDue(t)) {
    r.decision = update(y_star_ima, *fix);
    r.fix_used = true;
  }
  r.solution = output(y_star_ima, y_ima_hat, t);
  r.recentre = recentreDue(t, r.fix_used);
  return r;
}

bool JointLayer::recentreDue(Timestamp t, bool fix_used) const {
  if (!config_.closed_loop) return false;
  return fix_used || toSeconds(t - last_recentre_) >= config_.recentre_period - 1e-9;
}

void JointLayer::recentred(const nav::NavState& solution) {
  filter_.clearError();
  prev_nominal_ = solution;
  last_recentre_ = solution.t;
  ++recentres_;
}

}  // namespace imanav::fusion
