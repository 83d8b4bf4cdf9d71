#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/base/config_error.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::io;
using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string motionPath(const char* name) { return std::string(IMANAV_SOURCE_DIR) + "/configs/motion/" + name; }

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("imanav_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string loadError(const std::string& path) {
  try {
    loadMotionDefinition(path);
  } catch (const imanav::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("trajectory: paper flight timing and manoeuvres", "[trajectory]") {
  const MotionDefinition def = loadMotionDefinition(motionPath("paper-flight.yaml"));
  CHECK(def.duration() == Approx(600.0));
  const std::vector<TruthSample> truth = generateTrajectory(def);
  REQUIRE(truth.size() == 60001);
  double vmin = 1e9, vmax = 0, pmin = 0, pmax = 0, rmax = 0, hmin = 1e9, hmax = -1e9;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    REQUIRE(truth[k].nav.t == static_cast<Timestamp>(k) * 10'000'000);
    const double v = truth[k].nav.vel_enu.norm();
    const EulerAngles e = eulerFromQuat(truth[k].nav.q_nb);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
    pmin = std::min(pmin, e.pitch);
    pmax = std::max(pmax, e.pitch);
    rmax = std::max(rmax, std::abs(e.roll));
    hmin = std::min(hmin, truth[k].nav.llh.z());
    hmax = std::max(hmax, truth[k].nav.llh.z());
    // Velocity along the nose (no angle of attack / sideslip).
    const Vector3d v_b = truth[k].nav.q_nb.conjugate() * truth[k].nav.vel_enu;
    REQUIRE(std::abs(v_b.x()) < 1e-9);
    REQUIRE(std::abs(v_b.z()) < 1e-9);
  }
  CHECK(vmin == Approx(25.0));
  CHECK(vmax == Approx(50.0));
  CHECK(pmax > 7 * kDeg);
  CHECK(pmin < -5 * kDeg);
  CHECK(rmax > 25 * kDeg);
  CHECK(hmax - hmin > 400.0);
  const EulerAngles end = eulerFromQuat(truth.back().nav.q_nb);
  CHECK(wrapAngle(end.yaw - 60 * kDeg) == Approx(0).margin(1e-9));  // 90 - 150 + 120 - 60 = 0
}

TEST_CASE("trajectory: coordinated turn has no lateral specific force", "[trajectory]") {
  MotionDefinition def;
  def.initial_llh = Vector3d(31 * kDeg, 121 * kDeg, 300);
  def.initial_speed = 40;
  MotionSegment turn;
  turn.type = SegmentType::kTurn;
  turn.duration = 40;
  turn.heading_change = 120 * kDeg;
  def.segments = {turn};
  const std::vector<TruthSample> truth = generateTrajectory(def);
  const TruthSample& mid = truth[2000];
  const EulerAngles e = eulerFromQuat(mid.nav.q_nb);
  const double yaw_rate = 120 * kDeg / 35.0;  // plateau rate: change / (T - ramp)
  CHECK(e.roll == Approx(std::atan(40 * yaw_rate / 9.80665)).epsilon(1e-9));
  CHECK(e.roll > 10 * kDeg);
  // Lateral specific force: only the earth-rate / transport terms remain (~1e-3 m/s^2)
  // against g sin(roll) ~ 2 m/s^2 if the turn were flat.
  CHECK(std::abs(mid.f_b_instant.x()) < 1e-2);
  CHECK(mid.f_b_instant.z() == Approx(9.79 / std::cos(e.roll)).epsilon(2e-3));
}

TEST_CASE("trajectory: climb gains climb_rate x (T - ramp) of height", "[trajectory]") {
  MotionDefinition def;
  def.initial_llh = Vector3d(31 * kDeg, 121 * kDeg, 300);
  def.initial_speed = 30;
  MotionSegment climb;
  climb.type = SegmentType::kClimb;
  climb.duration = 60;
  climb.climb_rate = 4;
  def.segments = {climb};
  const std::vector<TruthSample> truth = generateTrajectory(def);
  CHECK(truth[3000].nav.vel_enu.z() == Approx(4.0).epsilon(1e-12));
  // During the ramps the vertical speed is V sin(A S(t)), not linear in S:
  // the gain differs from 4 m/s x 55 s by a fraction of a ramp.
  CHECK(truth.back().nav.llh.z() - 300 == Approx(4.0 * 55).epsilon(0.01));
  CHECK(truth.back().nav.vel_enu.z() == Approx(0).margin(1e-12));
}

TEST_CASE("trajectory: static motion senses gravity and earth rate only", "[trajectory]") {
  const MotionDefinition def = loadMotionDefinition(motionPath("static.yaml"));
  TrajectoryGenerator gen(def);
  TruthSample s;
  int n = 0;
  while (gen.next(s) && n++ < 500) {
    const Eigen::Matrix3d c_nb = s.nav.q_nb.toRotationMatrix().transpose();
    CHECK((s.f_b - c_nb * Vector3d(0, 0, normalGravity(s.nav.llh.x(), s.nav.llh.z()))).norm() < 1e-13);
    CHECK((s.w_ib_b - c_nb * earthRateEnu(s.nav.llh.x())).norm() < 1e-18);
    CHECK(s.nav.vel_enu.norm() == 0.0);
  }
}

TEST_CASE("trajectory: motion YAML errors name file:line:column", "[trajectory]") {
  const std::string head =
      "initial: {latitude: 31 deg, longitude: 121 deg, height: 10 m, speed: 20 m/s}\n"
      "segments:\n";
  std::string path = writeTemp("m1.yaml", head + "  - {type: cruise, duration: 10 s}\n  - {type: loop, duration: 5 s}\n");
  std::string msg = loadError(path);
  CHECK(msg.find(path + ":4:12") != std::string::npos);
  CHECK(msg.find("loop") != std::string::npos);
  path = writeTemp("m2.yaml", head + "  - {type: turn, duration: 10 s, climb_rate: 3 m/s}\n");
  msg = loadError(path);
  CHECK(msg.find(path + ":3:34") != std::string::npos);
  path = writeTemp("m3.yaml", head + "  - {type: cruise, duration: 10.005 s}\n");
  msg = loadError(path);
  CHECK(msg.find(path + ":3:5") != std::string::npos);
  CHECK(msg.find("IMU periods") != std::string::npos);
  path = writeTemp("m4.yaml", head + "  - {type: decelerate, duration: 10 s, speed_change: -30 m/s}\n");
  msg = loadError(path);
  CHECK(msg.find(path + ":3:5") != std::string::npos);
  CHECK(msg.find("negative") != std::string::npos);
  path = writeTemp("m5.yaml", head + "  - {type: climb, duration: 10 s, climb_rate: 3 deg}\n");
  msg = loadError(path);
  CHECK(msg.find(path + ":3:47") != std::string::npos);
  path = writeTemp("m6.yaml", head + "  - {type: static, duration: 10 s}\n");
  CHECK(loadError(path).find("zero speed") != std::string::npos);
}
