#include "imanav/fusion/local_layer.hpp"

#include <cmath>

#include "imanav/fusion/process_noise.hpp"

namespace imanav::fusion {
namespace {

LocalFilterConfig withNoise(const LocalLayerConfig& c) {
  LocalFilterConfig f = c.filter;
  if (f.sensors.states == SensorStates::kNone) {
    f.noise = processNoiseFrom(c.imu_noise, c.bias_window, 2.0);  // difference of two IMUs (docs/fusion.md)
  } else {
    f.noise = processNoiseWithSensorStates(c.imu_noise, f.sensors.scale_noise, 2.0);
    f.sensors.model = sensorStateModel(c.imu_noise);
  }
  return f;
}

}  // namespace

LocalLayer::LocalLayer(int imu_index, const LocalLayerConfig& config, std::unique_ptr<filters::Filter> filter)
    : filter_(imu_index, withNoise(config), std::move(filter)) {}

void LocalLayer::initialize(const Eigen::Vector3d& llh) {
  filter_.reset(llh);  // eq. (8)
  primed_ = false;
}

LocalStep LocalLayer::step(const nav::ImuMeasurement& sample, const nav::NavState& nav_s, const nav::NavState& nav_ref,
                           bool reference_switched) {
  LocalStep r;
  if (!primed_) {  // the first epoch only primes, as the mechanizations do
    primed_ = true;
    prev_nav_ = nav_s;
    r.primed_only = true;
    return r;
  }
  if (reference_switched) {
    restart(nav_s, nav_ref.llh, errorState(nav_s, nav_ref));
    r.restarted = r.valid = true;
    return r;
  }
  const double dt = toSeconds(nav_s.t - prev_nav_.t);
  const filters::FilterStatus ps =
      filter_.predict(errorContext(prev_nav_, sample), errorContext(nav_s, sample), dt);  // eqs. (9)-(12)
  LocalUpdate u;
  if (ps.ok()) u = filter_.update(nav_s, nav_ref);  // eqs. (13)-(20) with eq. (7)
  prev_nav_ = nav_s;
  r.valid = ps.ok() && u.status.ok() && std::isfinite(u.nis);
  r.nis = u.nis;
  r.status = ps.ok() ? u.status : ps;
  return r;
}

void LocalLayer::recentre(const nav::NavState& fused) {
  prev_nav_.q_nb = fused.q_nb;
  prev_nav_.vel_enu = fused.vel_enu;
  prev_nav_.llh = fused.llh;
  filter_.recentre(fused.llh);
}

void LocalLayer::restart(const nav::NavState& nav_s, const Eigen::Vector3d& reference_llh, const Vector9d& x0) {
  prev_nav_ = nav_s;
  primed_ = true;
  filter_.reset(reference_llh, x0);
}

}  // namespace imanav::fusion
