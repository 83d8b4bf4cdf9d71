#include "imanav/nav/gnss_sim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/gaussian.hpp"
#include "imanav/nav/yaml_quantity.hpp"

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

GnssSimConfig loadGnssSimConfig(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  GnssSimConfig c;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) ctx.fail(root, "expected a map of GNSS simulator settings");
  static const char* kKeys[] = {"rate",    "seed",          "position_sigma", "velocity_sigma",
                                "latency", "with_velocity", "outages",        "jumps"};
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (std::none_of(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; })) {
      ctx.fail(kv.first, "unknown GNSS simulator setting '" + key + "'");
    }
  }
  c.rate = ctx.quantityOr(root, "rate", "Hz", c.rate);
  if (!(c.rate > 0.0)) ctx.fail(root["rate"], "rate must be positive");
  if (root["seed"]) {
    try {
      c.seed = root["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      ctx.fail(root["seed"], "seed must be a non-negative integer");
    }
  }
  c.position_sigma_enu = ctx.vector3Or(root, "position_sigma", "m", c.position_sigma_enu);
  c.velocity_sigma_enu = ctx.vector3Or(root, "velocity_sigma", "m/s", c.velocity_sigma_enu);
  if ((c.position_sigma_enu.array() < 0.0).any()) ctx.fail(root["position_sigma"], "sigmas must be non-negative");
  if ((c.velocity_sigma_enu.array() < 0.0).any()) ctx.fail(root["velocity_sigma"], "sigmas must be non-negative");
  c.latency = fromSeconds(ctx.quantityOr(root, "latency", "s", 0.0));
  if (c.latency < 0) ctx.fail(root["latency"], "latency must be non-negative");
  if (root["with_velocity"]) c.with_velocity = root["with_velocity"].as<bool>();
  if (const YAML::Node o = root["outages"]) {
    if (!o.IsSequence()) ctx.fail(o, "expected a sequence of {start, end}");
    for (const auto& n : o) {
      GnssOutage g{fromSeconds(ctx.quantity(n, "start", "s")), fromSeconds(ctx.quantity(n, "end", "s"))};
      if (g.end <= g.start) ctx.fail(n, "outage end must be after its start");
      c.outages.push_back(g);
    }
  }
  if (const YAML::Node j = root["jumps"]) {
    if (!j.IsSequence()) ctx.fail(j, "expected a sequence of {time, offset, duration}");
    for (const auto& n : j) {
      GnssJump g;
      g.time = fromSeconds(ctx.quantity(n, "time", "s"));
      g.offset_enu = ctx.vector3(ctx.require(n, "offset"), "m");
      g.duration = fromSeconds(ctx.quantityOr(n, "duration", "s", 0.0));
      c.jumps.push_back(g);
    }
  }
  return c;
}

}  // namespace imanav::nav
