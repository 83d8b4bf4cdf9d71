#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/base/config_error.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/gnss_sim.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::io;
using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const std::vector<TruthSample>& flight() {
  static const std::vector<TruthSample> truth = [] {
    MotionDefinition def;
    def.initial_llh = Vector3d(31 * kDeg, 121 * kDeg, 300);
    def.initial_speed = 30;
    def.initial_attitude.yaw = 45 * kDeg;
    MotionSegment turn;
    turn.type = SegmentType::kTurn;
    turn.duration = 100;
    turn.heading_change = 180 * kDeg;
    MotionSegment acc;
    acc.type = SegmentType::kAccelerate;
    acc.duration = 100;
    acc.speed_change = 20;
    def.segments = {turn, acc};
    return generateTrajectory(def);
  }();
  return truth;
}

Vector3d enuError(const GnssMeasurement& m, const Vector3d& llh) { return llhDeltaToEnu(llh, m.llh - llh); }

const TruthSample& at(Timestamp t) { return flight()[static_cast<std::size_t>(t / 10'000'000)]; }

}  // namespace

TEST_CASE("gnss: fixes land on IMU epochs at the configured rate", "[gnss]") {
  GnssSimConfig c;
  c.rate = 5.0;
  const auto fixes = simulateGnss(flight(), c);
  REQUIRE(fixes.size() == 1001);  // 0 .. 200 s at 5 Hz
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    CHECK(fixes[i].t == static_cast<Timestamp>(i) * 200'000'000);
    CHECK(fixes[i].pos_std_enu == c.position_sigma_enu);
    CHECK(fixes[i].valid);
  }
  c.rate = 3.0;  // 333.333... ms is not a multiple of 10 ms
  CHECK_THROWS_AS(simulateGnss(flight(), c), std::invalid_argument);
}

TEST_CASE("gnss: same seed, same data; other seed, other data", "[gnss]") {
  GnssSimConfig c;
  c.seed = 11;
  const auto a = simulateGnss(flight(), c), b = simulateGnss(flight(), c);
  c.seed = 12;
  const auto d = simulateGnss(flight(), c);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == d.size());
  int same_as_other = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].llh == b[i].llh);
    CHECK(a[i].vel_enu == b[i].vel_enu);
    same_as_other += a[i].llh == d[i].llh ? 1 : 0;
  }
  CHECK(same_as_other == 0);
}

TEST_CASE("gnss: noise statistics match the ENU sigmas", "[gnss]") {
  GnssSimConfig c;
  c.rate = 10.0;
  c.position_sigma_enu = Vector3d(2.0, 3.0, 5.0);
  c.velocity_sigma_enu = Vector3d(0.1, 0.2, 0.3);
  Vector3d sp = Vector3d::Zero(), sv = Vector3d::Zero(), mp = Vector3d::Zero();
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    c.seed = seed;
    for (const auto& f : simulateGnss(flight(), c)) {
      const TruthSample& s = at(f.t);
      const Vector3d e = enuError(f, s.nav.llh);
      const Vector3d v = f.vel_enu - s.nav.vel_enu;
      sp += e.cwiseProduct(e);
      sv += v.cwiseProduct(v);
      mp += e;
      ++n;
    }
  }
  // n = 10005: std error of a sigma estimate is 0.7 %; bounds at ~5 std errors.
  for (int i = 0; i < 3; ++i) {
    CHECK(std::sqrt(sp(i) / n) == Approx(c.position_sigma_enu(i)).epsilon(0.035));
    CHECK(std::sqrt(sv(i) / n) == Approx(c.velocity_sigma_enu(i)).epsilon(0.035));
    CHECK(std::abs(mp(i) / n) < 5 * c.position_sigma_enu(i) / std::sqrt(n));
  }
}

TEST_CASE("gnss: latency, outages and jumps", "[gnss]") {
  GnssSimConfig c;
  c.position_sigma_enu.setZero();
  c.velocity_sigma_enu.setZero();
  c.latency = 250'000'000;  // 0.25 s
  c.outages = {{50 * kNanosPerSecond, 60 * kNanosPerSecond}};
  c.jumps = {{120 * kNanosPerSecond, Vector3d(5, -3, 1), 10 * kNanosPerSecond},
             {150 * kNanosPerSecond, Vector3d(0, 0, -2), 0}};
  const auto fixes = simulateGnss(flight(), c);
  CHECK(fixes.size() == 201 - 10 - 1);  // outage, and no truth 0.25 s before t = 0
  for (const auto& f : fixes) {
    CHECK((f.t < 50 * kNanosPerSecond || f.t >= 60 * kNanosPerSecond));
    const TruthSample& delayed = at(f.t - c.latency);
    Vector3d expected = Vector3d::Zero();
    if (f.t >= 120 * kNanosPerSecond && f.t < 130 * kNanosPerSecond) expected += Vector3d(5, -3, 1);
    if (f.t >= 150 * kNanosPerSecond) expected += Vector3d(0, 0, -2);
    if (f.t == 0) continue;  // no truth 0.25 s before the start
    CHECK((enuError(f, delayed.nav.llh) - expected).norm() < 1e-6);
    CHECK((f.vel_enu - delayed.nav.vel_enu).norm() < 1e-12);
  }
  CHECK(fixes.front().t == kNanosPerSecond);  // the t = 0 fix has no truth 0.25 s earlier
  // A latency off the IMU grid interpolates the truth (30 m/s: 1.5 cm per 0.5 ms).
  c.latency = 255'000'000;
  c.jumps.clear();
  const auto off = simulateGnss(flight(), c);
  const GnssMeasurement& f = off[10];
  const Vector3d a = at(f.t - 260'000'000).nav.llh, b = at(f.t - 250'000'000).nav.llh;
  CHECK((enuError(f, 0.5 * (a + b))).norm() < 1e-4);
  CHECK(llhDeltaToEnu(a, b - a).norm() > 0.2);
}

TEST_CASE("gnss: YAML configuration", "[gnss]") {
  const auto path = (std::filesystem::temp_directory_path() / "imanav_test_gnss.yaml").string();
  std::ofstream(path) << "rate: 2 Hz\n"
                         "seed: 99\n"
                         "position_sigma: {value: [1, 2, 3], unit: m}\n"
                         "velocity_sigma: [5 cm/s, 5 cm/s, 10 cm/s]\n"
                         "latency: 50 ms\n"
                         "outages: [{start: 100 s, end: 130 s}]\n"
                         "jumps: [{time: 300 s, offset: {value: [5, -3, 0], unit: m}, duration: 10 s}]\n";
  const GnssSimConfig c = loadGnssSimConfig(path);
  CHECK(c.rate == 2.0);
  CHECK(c.seed == 99);
  CHECK(c.position_sigma_enu == Vector3d(1, 2, 3));
  CHECK(c.velocity_sigma_enu.z() == Approx(0.1));
  CHECK(c.latency == 50'000'000);
  REQUIRE(c.outages.size() == 1);
  CHECK(c.outages[0].end == 130 * kNanosPerSecond);
  REQUIRE(c.jumps.size() == 1);
  CHECK(c.jumps[0].offset_enu == Vector3d(5, -3, 0));
  CHECK(c.jumps[0].duration == 10 * kNanosPerSecond);
  std::ofstream(path) << "rate: 1 Hz\nlatency: 3 deg\n";
  try {
    loadGnssSimConfig(path);
    FAIL("no throw");
  } catch (const imanav::ConfigError& e) {
    CHECK(std::string(e.what()).find(path + ":2:10") != std::string::npos);
  }
}
