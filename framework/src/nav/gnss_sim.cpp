#include "imanav/nav/gnss_sim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "imanav/base/gaussian.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::nav {
namespace {

// Truth position/velocity at time t (linear interpolation between samples).
bool truthAt(const std::vector<TruthSample>& truth, Timestamp t, Eigen::Vector3d& llh, Eigen::Vector3d& vel) {
  if (t < truth.front().nav.t || t > truth.back().nav.t) return false;
  auto it = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const TruthSample& s, Timestamp v) { return s.nav.t < v; });
  if (it->nav.t == t) {
    llh = it->nav.llh;
    vel = it->nav.vel_enu;
    return true;
  }
  const TruthSample& b = *it;
  const TruthSample& a = *(it - 1);
  const double w = static_cast<double>(t - a.nav.t) / static_cast<double>(b.nav.t - a.nav.t);
  llh = a.nav.llh + w * (b.nav.llh - a.nav.llh);
  vel = a.nav.vel_enu + w * (b.nav.vel_enu - a.nav.vel_enu);
  return true;
}

}  // namespace

std::vector<GnssMeasurement> simulateGnss(const std::vector<TruthSample>& truth, const GnssSimConfig& c) {
  std::vector<GnssMeasurement> out;
  if (truth.size() < 2) return out;
  if (!(c.rate > 0.0)) throw std::invalid_argument("GNSS rate must be positive");
  const Timestamp period = static_cast<Timestamp>(std::llround(1e9 / c.rate));
  const Timestamp imu_period = truth[1].nav.t - truth[0].nav.t;
  if (imu_period <= 0 || period % imu_period != 0) {
    throw std::invalid_argument("GNSS period must be a whole number of IMU periods");
  }
  if (c.latency < 0) throw std::invalid_argument("GNSS latency must be non-negative");
  if ((c.position_sigma_enu.array() < 0.0).any() || (c.velocity_sigma_enu.array() < 0.0).any()) {
    throw std::invalid_argument("GNSS sigmas must be non-negative");
  }
  GaussianRng rng(c.seed);
  for (const TruthSample& s : truth) {
    const Timestamp t = s.nav.t;
    if (t % period != 0) continue;
    const bool in_outage =
        std::any_of(c.outages.begin(), c.outages.end(), [t](const GnssOutage& o) { return t >= o.start && t < o.end; });
    if (in_outage) continue;
    Eigen::Vector3d llh, vel;
    if (!truthAt(truth, t - c.latency, llh, vel)) continue;
    Eigen::Vector3d dpos(c.position_sigma_enu.x() * rng(), c.position_sigma_enu.y() * rng(),
                         c.position_sigma_enu.z() * rng());
    const Eigen::Vector3d dvel(c.velocity_sigma_enu.x() * rng(), c.velocity_sigma_enu.y() * rng(),
                               c.velocity_sigma_enu.z() * rng());
    for (const GnssJump& j : c.jumps) {
      if (t >= j.time && (j.duration <= 0 || t < j.time + j.duration)) dpos += j.offset_enu;
    }
    GnssMeasurement m;
    m.t = t;
    m.llh = llh + enuToLlhDelta(llh, dpos);
    m.vel_enu = vel + dvel;
    m.pos_std_enu = c.position_sigma_enu;
    m.vel_std_enu = c.velocity_sigma_enu;
    m.valid = true;
    m.has_velocity = c.with_velocity;
    if (!c.with_velocity) m.vel_enu.setZero();
    out.push_back(m);
  }
  return out;
}

}  // namespace imanav::nav
