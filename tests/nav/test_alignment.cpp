// Initial alignment without truth (nav/alignment.hpp): a simulated car that
// stands still, then drives off and turns, seen by a biased, noisy MEMS IMU
// and by GNSS fixes at their own times (not IMU epochs).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "imanav/nav/alignment.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::nav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;

MotionDefinition carDrive(double static_s, double initial_speed) {
  MotionDefinition d;
  d.imu_rate = 100.0;
  d.initial_llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  d.initial_speed = initial_speed;
  d.initial_attitude = EulerAngles{-60.0 * kDeg, 1.5 * kDeg, -2.0 * kDeg};
  if (static_s > 0.0) d.segments.push_back({SegmentType::kStatic, static_s});
  MotionSegment go{SegmentType::kAccelerate, 10.0};
  go.speed_change = 12.0;
  d.segments.push_back(go);
  MotionSegment turn{SegmentType::kTurn, 10.0};
  turn.heading_change = 90.0 * kDeg;
  d.segments.push_back(turn);
  d.segments.push_back({SegmentType::kCruise, 10.0});
  return d;
}

ImuNoiseModel industrialMems() {
  ImuNoiseModel m;
  m.gyro.white = 0.3 * kDeg / 60.0;   // 0.3 deg/sqrt(h)
  m.accel.white = 0.1 / 60.0;         // 0.1 m/s/sqrt(h)
  return m;
}

struct Run {
  AlignmentResult result;
  TruthSample truth;  // at result.state.t
  Eigen::Vector3d true_gyro_bias;
};

// Replays the drive through the alignment; GNSS fixes at 4 Hz, 3.7 ms after
// an IMU epoch, with the true position and velocity (1 cm / 2 cm/s sigmas),
// each passed through `corrupt` (with its speed) before the alignment sees it.
using Corruption = std::function<void(GnssMeasurement&, double speed)>;
Run align(const MotionDefinition& drive, std::uint64_t seed, bool fix_velocity, const Corruption& corrupt = {}) {
  ImuDeterministicErrors errors;
  errors.gyro.bias = Eigen::Vector3d(300.0, -200.0, 150.0) * kDegPerHour;
  errors.accel.bias = Eigen::Vector3d(0.02, -0.03, 0.05);
  ImuSimulator imu(errors, industrialMems(), seed);
  InitialAlignment alignment;
  const std::vector<TruthSample> truth = generateTrajectory(drive);
  Run run;
  run.true_gyro_bias = errors.gyro.bias;
  const Timestamp fix_offset = 3'700'000;
  for (std::size_t k = 1; k < truth.size() && !alignment.done(); ++k) {
    ImuMeasurement m;
    m.t = truth[k].nav.t;
    m.gyro = truth[k].w_ib_b;
    m.accel = truth[k].f_b;
    alignment.addImu(imu.apply(m, 0.01));
    if (k % 25 == 0 && k + 1 < truth.size()) {
      // Position and velocity at t + 3.7 ms, interpolated between the epochs.
      const double a = 0.37;
      GnssMeasurement fix;
      fix.t = m.t + fix_offset;
      fix.llh = (1 - a) * truth[k].nav.llh + a * truth[k + 1].nav.llh;
      fix.vel_enu = (1 - a) * truth[k].nav.vel_enu + a * truth[k + 1].nav.vel_enu;
      fix.pos_std_enu = Eigen::Vector3d::Constant(0.01);
      fix.vel_std_enu = Eigen::Vector3d::Constant(0.02);
      fix.has_velocity = fix_velocity;
      if (corrupt) corrupt(fix, std::hypot(fix.vel_enu.x(), fix.vel_enu.y()));
      alignment.addGnss(fix);
      if (alignment.done()) run.truth = truth[k];
    }
  }
  REQUIRE(alignment.done());
  run.result = alignment.result();
  return run;
}

EulerAngles attitudeError(const Run& run) {
  const EulerAngles est = eulerFromQuat(run.result.state.q_nb);
  const EulerAngles tru = eulerFromQuat(run.truth.nav.q_nb);
  return {wrapAngle(est.yaw - tru.yaw), est.pitch - tru.pitch, est.roll - tru.roll};
}

}  // namespace

TEST_CASE("alignment: static start levels, estimates the gyro bias, takes the heading from the GNSS track",
          "[alignment]") {
  const bool with_velocity = GENERATE(true, false);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const Run run = align(carDrive(30.0, 0.0), seed, with_velocity);
    const AlignmentResult& r = run.result;
    INFO("seed " << seed << ", fix velocity " << with_velocity << ": " << r.summary);
    CHECK(r.levelled);
    CHECK(toSeconds(r.static_end - r.static_start) > 27.0);
    CHECK(toSeconds(r.static_end) <= 31.5);  // the acceleration ramps up from 30 s
    // Heading fix: the first at >= 3 m/s, i.e. early in the acceleration.
    CHECK(toSeconds(r.heading_fix_time) > 30.0);
    CHECK(toSeconds(r.heading_fix_time) < 34.0);
    CHECK(r.state.t == run.truth.nav.t);
    CHECK(r.state.t <= r.heading_fix_time);

    const EulerAngles err = attitudeError(run);
    // Roll and pitch: the accelerometer bias tilts the levelling by about b/g
    // (0.02-0.03 m/s^2: 0.1-0.2 deg); the sigma covers it.
    CHECK(std::abs(err.roll) < 0.4 * kDeg);
    CHECK(std::abs(err.pitch) < 0.4 * kDeg);
    CHECK(std::abs(err.roll) < 3.0 * r.attitude_sigma.x());
    CHECK(std::abs(err.pitch) < 3.0 * r.attitude_sigma.y());
    CHECK(std::abs(err.yaw) < 1.0 * kDeg);
    CHECK(std::abs(err.yaw) < 3.0 * r.attitude_sigma.z());
    // Gyro bias to within the horizontal Earth rate and the noise.
    CHECK((r.gyro_bias - run.true_gyro_bias).norm() < 20.0 * kDegPerHour);
    // Position and velocity brought to the IMU epoch before the fix.
    CHECK(llhDeltaToEnu(run.truth.nav.llh, r.state.llh - run.truth.nav.llh).norm() < 0.05);
    CHECK((r.state.vel_enu - run.truth.nav.vel_enu).norm() < (with_velocity ? 0.1 : 0.3));
  }
}

TEST_CASE("alignment: a recording that starts moving aligns from the track with wide tilt sigmas", "[alignment]") {
  const Run run = align(carDrive(0.0, 8.0), 7, true);
  const AlignmentResult& r = run.result;
  INFO(r.summary);
  CHECK_FALSE(r.levelled);
  CHECK(r.gyro_bias.isZero());
  // The second fix (0.5 s): the first has no earlier track to be checked against.
  CHECK(toSeconds(r.heading_fix_time) > 0.3);
  CHECK(toSeconds(r.heading_fix_time) < 0.55);
  CHECK(r.inconsistent_fixes == 0);
  const EulerAngles err = attitudeError(run);
  CHECK(std::abs(err.yaw) < 1.0 * kDeg);
  // Roll 0 and the climb angle: the true -2 deg roll and 1.5 deg pitch are in the sigma.
  CHECK(std::abs(err.roll) < 3.0 * r.attitude_sigma.x());
  CHECK(std::abs(err.pitch) < 3.0 * r.attitude_sigma.y());
  CHECK(r.attitude_sigma.x() >= 3.0 * kDeg - 1e-12);
  CHECK_THAT(r.summary, Catch::Contains("without a static period"));
}

TEST_CASE("alignment: no fix before the vehicle moves, invalid fixes ignored", "[alignment]") {
  InitialAlignment alignment;
  ImuMeasurement m;
  m.accel = Eigen::Vector3d(0.0, 0.0, 9.79);
  for (int k = 0; k < 1000; ++k) {
    m.t = k * 10'000'000LL;
    alignment.addImu(m);
  }
  GnssMeasurement fix;
  fix.t = m.t;
  fix.llh = Eigen::Vector3d(0.5, 2.0, 10.0);
  fix.vel_enu = Eigen::Vector3d(0.05, 0.02, 0.0);  // standing
  alignment.addGnss(fix);
  CHECK_FALSE(alignment.done());
  fix.vel_enu = Eigen::Vector3d(10.0, 0.0, 0.0);
  fix.valid = false;
  alignment.addGnss(fix);
  CHECK_FALSE(alignment.done());
  fix.valid = true;
  alignment.addGnss(fix);
  CHECK_FALSE(alignment.done());  // 10 m/s at once after standing: not what an IMU at rest allows
  fix.t += 1'000'000'000;          // 1 s later: 10 m/s^2 is
  fix.llh.y() += 10.0 / (normalRadius(fix.llh.x()) * std::cos(fix.llh.x()));
  alignment.addGnss(fix);
  REQUIRE(alignment.done());
  CHECK(alignment.result().inconsistent_fixes == 1);
  CHECK_THAT(alignment.result().summary, Catch::Contains("1 earlier fixes skipped"));
  CHECK(eulerFromQuat(alignment.result().state.q_nb).yaw == Approx(90.0 * kDeg));
}

TEST_CASE("alignment: one wrong fix is skipped, the fixes after it align", "[alignment]") {
  // A corrupt record or a multipath jump in the first fix fast enough for the
  // heading: a position 400 m off (without reported velocity its differenced
  // track is 1,600 m/s off), a reported velocity 40 m/s off, or a position
  // off while the reported velocity is right.
  struct Kind {
    const char* what;
    bool fix_velocity;
    std::function<void(GnssMeasurement&)> change;
  };
  const Kind kinds[] = {
      {"position, differenced track", false, [](GnssMeasurement& f) { f.llh.x() += 400.0 / 6.4e6; }},
      {"reported velocity", true, [](GnssMeasurement& f) { f.vel_enu.y() += 40.0; }},
      {"position, reported velocity", true, [](GnssMeasurement& f) { f.llh.z() += 400.0; }},
  };
  for (const Kind& kind : kinds) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      bool corrupted = false;
      const Run run = align(carDrive(30.0, 0.0), seed, kind.fix_velocity, [&](GnssMeasurement& fix, double speed) {
        if (corrupted || speed < 3.0) return;
        kind.change(fix);
        corrupted = true;
      });
      const AlignmentResult& r = run.result;
      INFO(kind.what << ", seed " << seed << ": " << r.summary);
      REQUIRE(corrupted);
      CHECK(r.inconsistent_fixes >= 1);
      // The wrong fix and the one after it (checked against the wrong one);
      // a differenced track is wrong at two fixes, so one more.
      CHECK(r.inconsistent_fixes <= (kind.fix_velocity ? 2 : 3));
      CHECK_THAT(r.summary, Catch::Contains("earlier fixes skipped"));
      // As good as without the wrong fix (the clean test's bounds).
      CHECK(std::abs(attitudeError(run).yaw) < 1.0 * kDeg);
      CHECK(llhDeltaToEnu(run.truth.nav.llh, r.state.llh - run.truth.nav.llh).norm() < 0.05);
      CHECK((r.state.vel_enu - run.truth.nav.vel_enu).norm() < (kind.fix_velocity ? 0.1 : 0.3));
    }
  }
}
