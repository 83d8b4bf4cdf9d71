// Issue #15 item 4, a gate that cannot lock the filter out. The real drive:
// u-blox RTK fixes at 4 Hz with 1 cm sigmas (position only), a 100 Hz MEMS
// IMU, a car static at the start whose initial attitude is worse than the
// filter's P0 says. With the gate as it was (armed from the first fix, a
// re-opening that raises the measured variances only) the filter gates the
// fixes within seconds and never corrects velocity and attitude again; with
// the defaults (armed after 20 accepted fixes, re-opening and early fixes
// scale the whole P) it converges. Simulated here over several seeds.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>

#include "engines.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

namespace {

constexpr double kDeg = M_PI / 180.0;

// 20 s static, then a drive: accelerate to 15 m/s, a 90 deg turn, cruise.
const std::vector<nav::TruthSample>& carTruth() {
  static const std::vector<nav::TruthSample> truth = [] {
    nav::MotionDefinition def;
    def.imu_rate = 100.0;
    def.initial_llh = Eigen::Vector3d(48.0 * kDeg, 11.0 * kDeg, 520.0);
    def.initial_attitude.yaw = 30.0 * kDeg;
    auto seg = [](nav::SegmentType type, double duration) {
      nav::MotionSegment s;
      s.type = type;
      s.duration = duration;
      return s;
    };
    def.segments.push_back(seg(nav::SegmentType::kStatic, 20.0));
    nav::MotionSegment acc = seg(nav::SegmentType::kAccelerate, 10.0);
    acc.speed_change = 15.0;
    def.segments.push_back(acc);
    def.segments.push_back(seg(nav::SegmentType::kCruise, 20.0));
    nav::MotionSegment turn = seg(nav::SegmentType::kTurn, 20.0);
    turn.heading_change = 90.0 * kDeg;
    def.segments.push_back(turn);
    def.segments.push_back(seg(nav::SegmentType::kCruise, 50.0));
    return nav::generateTrajectory(def);
  }();
  return truth;
}

struct CarRun {
  double vel_error_end = 0.0;   // RMS 3-D velocity error over the last 20 s [m/s]
  double vel_error_max = 0.0;   // over the whole run
  double att_error_end = 0.0;   // attitude error norm at the end [rad]
  GnssGateStats stats;
  bool spd = true;              // every covariance after a raise symmetric positive definite
};

CarRun driveCar(std::uint64_t seed, const GnssGateConfig& gate, const Eigen::Vector3d& attitude_error) {
  const std::vector<nav::TruthSample>& tr = carTruth();
  const nav::ImuDeterministicErrors& errors = table1().imus[0];
  nav::ImuSimulator imu(errors, memsNoise(), seed * 1000 + 7);
  const nav::ImuCalibrator calibrator(errors);
  nav::GnssSimConfig g;
  g.rate = 4.0;
  g.position_sigma_enu.setConstant(0.01);
  g.with_velocity = false;
  g.seed = seed * 7919 + 3;
  const std::vector<nav::GnssMeasurement> fixes = nav::simulateGnss(tr, g);

  SingleImuConfig c = singleConfig(memsNoise());
  c.noise_scale = 1.0;
  c.filter.gate = gate;
  SingleImuEngine engine(c);
  // The initial attitude is worse than P0 (0.1, 0.1, 0.5 deg) says.
  nav::NavState init = tr.front().nav;
  init.q_nb = nav::quatFromRotationVector(attitude_error) * init.q_nb;
  engine.initialize(init);
  CarRun r;
  const double dt = toSeconds(tr[1].nav.t - tr[0].nav.t);
  const double end = toSeconds(tr.back().nav.t);
  double v2 = 0.0;
  int n = 0;
  std::size_t gi = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    nav::ImuMeasurement m;
    m.t = tr[k].nav.t;
    m.gyro = tr[k].w_ib_b;
    m.accel = tr[k].f_b;
    engine.addImu(calibrator.apply(imu.apply(m, dt)));
    while (gi < fixes.size() && fixes[gi].t <= tr[k].nav.t) {
      const GnssDecision d = engine.addGnss(fixes[gi++]);
      if (d.recovered || d.before_armed) {
        const Matrix9d P = engine.filter().covariance9();
        r.spd = r.spd && (P - P.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * P.cwiseAbs().maxCoeff() &&
                Eigen::LLT<Matrix9d>(P).info() == Eigen::Success;
      }
    }
    const double ev = (engine.solution().vel_enu - tr[k].nav.vel_enu).norm();
    r.vel_error_max = std::max(r.vel_error_max, std::isfinite(ev) ? ev : 1e300);
    if (toSeconds(tr[k].nav.t) > end - 20.0) {
      v2 += ev * ev;
      ++n;
    }
  }
  r.vel_error_end = std::sqrt(v2 / n);
  r.att_error_end = nav::attitudeError(engine.solution().q_nb, tr.back().nav.q_nb).norm();
  r.stats = engine.filter().gate().stats();
  return r;
}

GnssGateConfig gateBeforeIssue15() {
  GnssGateConfig g;
  g.arm_after = 0;
  g.inflation = GateInflation::kMeasuredStates;
  return g;
}

}  // namespace

TEST_CASE("fusion: a static start with 1 cm fixes and a poor initial attitude locks the old gate out, not the new one",
          "[fusion][gate][lockout]") {
  // Tilt errors of 1 and 2 deg, heading errors of 6 and 12 deg (P0: 0.1 and 0.5 deg).
  for (const double tilt : {1.0, 2.0}) {
    const Eigen::Vector3d error(tilt * kDeg, -tilt * kDeg, 6.0 * tilt * kDeg);
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      INFO("tilt error " << tilt << " deg, seed " << seed);
      const CarRun before = driveCar(seed, gateBeforeIssue15(), error);
      const CarRun now = driveCar(seed, GnssGateConfig{}, error);
      INFO("before: velocity error " << before.vel_error_end << " m/s at the end, gated " << before.stats.gated
                                     << ", first at " << before.stats.first_gated_t * 1e-9 << " s, NIS "
                                     << before.stats.first_gated_nis << "; now: velocity error " << now.vel_error_end
                                     << " m/s, gated " << now.stats.gated << ", before armed "
                                     << now.stats.before_armed);
      // Before: gated within seconds of the (static) start, then most fixes
      // gated and the velocity error growing with the drive (tens of m/s).
      CHECK(before.stats.first_gated_t < fromSeconds(5.0));
      CHECK(before.stats.gated > before.stats.accepted);
      CHECK(before.vel_error_end > 10.0);
      CHECK(before.att_error_end > 0.05);
      // Now: converged to the noise of 1 cm fixes, attitude corrected,
      // covariance symmetric positive definite after every raise.
      CHECK(now.stats.before_armed >= 1);
      CHECK(now.stats.gated <= 5);
      CHECK(now.vel_error_end < 0.02);
      CHECK(now.att_error_end < 0.015);
      CHECK(now.vel_error_max < 1.0);
      CHECK(now.spd);
    }
  }
}
