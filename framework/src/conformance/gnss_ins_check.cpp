#include "gnss_ins_check.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "imanav/base/gaussian.hpp"
#include "imanav/fusion/nav_difference.hpp"
#include "imanav/fusion/single_imu_engine.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/trajectory.hpp"

namespace imanav::conformance::detail {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kMg = 9.80665e-3;
// Samples before this time are not scored (the sensor states converge).
constexpr double kScoreAfter = 25.0;
// The gross-consistency band of the mean NEES per state (not a chi-square
// band: the error model is a first-order one and the true sensor errors are
// fixed, not drawn from P(0)); a wrong covariance update is off by far more.
constexpr double kLow = 0.5, kHigh = 2.0;
// The 21 states are also run with the covariance propagated over intervals
// of this length (the plugins' default covariance_interval).
constexpr double kInterval = 0.05;  // s

nav::MotionDefinition drive() {
  nav::MotionDefinition d;
  d.imu_rate = 100.0;
  d.initial_llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  d.initial_speed = 10.0;
  d.initial_attitude = nav::EulerAngles{30.0 * kDeg, 0.0, 0.0};
  auto seg = [&](nav::SegmentType type, double duration, double speed, double heading_deg) {
    nav::MotionSegment s{type, duration};
    s.speed_change = speed;
    s.heading_change = heading_deg * kDeg;
    d.segments.push_back(s);
  };
  seg(nav::SegmentType::kTurn, 15, 0, 90);
  seg(nav::SegmentType::kAccelerate, 10, 5, 0);
  seg(nav::SegmentType::kTurn, 15, 0, -120);
  seg(nav::SegmentType::kCruise, 10, 0, 0);
  seg(nav::SegmentType::kTurn, 10, 0, 60);
  seg(nav::SegmentType::kAccelerate, 10, -5, 0);
  return d;
}

struct Tallies {
  double nees = 0.0;
  long samples = 0;
  std::string failure;
};

// One seeded run with the given sensor states; the NEES of the 9 navigation
// states after every accepted fix past kScoreAfter.
// An error state of the check, and the covariance propagation interval.
struct Variant {
  fusion::SensorStates states;
  double interval;  // s (GnssInsConfig::propagation_interval)
};

void runOnce(const std::vector<nav::TruthSample>& truth, const filters::FilterFactory& make, const Variant& v,
             std::uint64_t seed, Tallies& t) {
  const fusion::SensorStates states = v.states;
  nav::ImuDeterministicErrors errors;  // what the states model, nothing more
  if (states != fusion::SensorStates::kNone) {
    errors.gyro.bias = Eigen::Vector3d(100.0, -80.0, 60.0) * kDegPerHour;
    errors.accel.bias = Eigen::Vector3d(3.0, -2.0, 4.0) * kMg;
  }
  if (states == fusion::SensorStates::kBiasesAndScales) {
    errors.gyro.scale += Eigen::Vector3d(1000.0, -800.0, 600.0) * 1e-6;
    errors.accel.scale += Eigen::Vector3d(-600.0, 800.0, 500.0) * 1e-6;
  }
  nav::ImuNoiseModel noise;
  noise.gyro.white = 0.3 * kDeg / 60.0;
  noise.accel.white = 0.1 / 60.0;
  fusion::SingleImuConfig c;
  c.imu_noise = noise;
  c.filter_factory = make;
  c.filter.sensors.states = states;
  c.filter.propagation_interval = v.interval;
  c.filter.sensors.initial_gyro_bias_sigma = 100.0 * kDegPerHour;
  c.filter.sensors.initial_accel_bias_sigma = 4.0 * kMg;
  fusion::SingleImuEngine engine(c);
  fusion::InitialUncertainty sigma;
  sigma.attitude = Eigen::Vector3d(0.2, 0.2, 1.0) * kDeg;
  sigma.velocity = Eigen::Vector3d::Constant(0.1);
  sigma.position = Eigen::Vector3d::Constant(1.0);
  GaussianRng rng(seed);
  nav::NavState start = truth.front().nav;  // drawn from P(0)
  start.vel_enu += sigma.velocity.cwiseProduct(Eigen::Vector3d(rng(), rng(), rng()));
  start.llh += nav::enuToLlhDelta(start.llh, sigma.position.cwiseProduct(Eigen::Vector3d(rng(), rng(), rng())));
  fusion::Vector9d tilt = fusion::Vector9d::Zero();
  tilt.head<3>() = sigma.attitude.cwiseProduct(Eigen::Vector3d(rng(), rng(), rng()));
  start = fusion::correctNav(start, tilt);
  engine.initialize(start, sigma);
  nav::ImuSimulator imu(errors, noise, seed + 1000);
  const Eigen::Vector3d pos_sigma(0.5, 0.5, 1.0), vel_sigma(0.05, 0.05, 0.1);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    nav::ImuMeasurement m;
    m.t = truth[k].nav.t;
    m.gyro = truth[k].w_ib_b;
    m.accel = truth[k].f_b;
    engine.addImu(k == 0 ? nav::applyDeterministicErrors(m, errors) : imu.apply(m, 0.01));
    if (k == 0 || k % 100 != 0) continue;
    nav::GnssMeasurement fix;
    fix.t = m.t;
    fix.llh = truth[k].nav.llh +
              nav::enuToLlhDelta(truth[k].nav.llh, pos_sigma.cwiseProduct(Eigen::Vector3d(rng(), rng(), rng())));
    fix.vel_enu = truth[k].nav.vel_enu + vel_sigma.cwiseProduct(Eigen::Vector3d(rng(), rng(), rng()));
    fix.pos_std_enu = pos_sigma;
    fix.vel_std_enu = vel_sigma;
    const fusion::GnssDecision d = engine.addGnss(fix);
    if (d.verdict == fusion::GnssVerdict::kFilterError) {
      t.failure = std::string("update failed: ") + d.reason.data();
      return;
    }
    if (d.verdict != fusion::GnssVerdict::kAccepted || toSeconds(m.t) < kScoreAfter) continue;
    const fusion::Vector9d e = fusion::errorState(engine.solution(), truth[k].nav);
    const fusion::Matrix9d P = engine.filter().covariance9();
    const Eigen::LLT<fusion::Matrix9d> llt(P);
    if (llt.info() != Eigen::Success || !e.allFinite()) {
      t.failure = "covariance not positive definite or error not finite at " + std::to_string(toSeconds(m.t)) + " s";
      return;
    }
    t.nees += e.dot(llt.solve(e));
    ++t.samples;
  }
}

}  // namespace

CheckLine gnssInsCheck(const PluginDescriptor& d, const filters::FilterFactory& make, const ConformanceOptions& o) {
  CheckLine l;
  l.plugin = d.name;
  l.check = "gnss_ins_error_states";
  l.measure = "NEES/9";
  char bound[64];
  std::snprintf(bound, sizeof bound, "in [%.3g, %.3g] for 9, 15, 21, 21@%.3gs states", kLow, kHigh, kInterval);
  l.bound = bound;
  l.threshold = kHigh;
  const std::vector<nav::TruthSample> truth = nav::generateTrajectory(drive());
  const int runs = o.quick ? 3 : 10;
  const std::uint64_t seed0 = o.seed.value_or(21);
  l.pass = true;
  double worst = 1.0;  // the mean NEES per state farthest from 1
  std::string detail;
  for (const Variant& v : {Variant{fusion::SensorStates::kNone, 0.0}, Variant{fusion::SensorStates::kBiases, 0.0},
                           Variant{fusion::SensorStates::kBiasesAndScales, 0.0},
                           Variant{fusion::SensorStates::kBiasesAndScales, kInterval}}) {
    Tallies t;
    for (int r = 0; r < runs && t.failure.empty(); ++r) {
      try {
        runOnce(truth, make, v, seed0 + 97 * static_cast<std::uint64_t>(r), t);
      } catch (const std::exception& e) {
        t.failure = std::string("threw: ") + e.what();
      }
    }
    std::string name = std::to_string(9 + fusion::sensorStateCount(v.states)) + " states";
    if (v.interval > 0.0) {
      char every[48];
      std::snprintf(every, sizeof every, " (covariance every %.3g s)", v.interval);
      name += every;
    }
    if (!t.failure.empty() || t.samples == 0) {
      l.pass = false;
      detail += name + ": " + (t.failure.empty() ? "no fix accepted" : t.failure) + "; ";
      continue;
    }
    const double nees = t.nees / t.samples / 9.0;
    const bool ok = nees >= kLow && nees <= kHigh;
    l.pass = l.pass && ok;
    if (std::abs(std::log(nees)) > std::abs(std::log(worst))) worst = nees;
    char buf[48];
    std::snprintf(buf, sizeof buf, " %.3g%s; ", nees, ok ? "" : " (out of band)");
    detail += name + buf;
  }
  l.measured = worst;
  l.detail = detail + std::to_string(runs) + " runs of a 70 s drive with the modelled IMU errors";
  return l;
}

}  // namespace imanav::conformance::detail
