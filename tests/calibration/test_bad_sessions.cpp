// Sessions that cannot give a trustworthy answer: a clear error or a flagged
// position, never a silent wrong result.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace imanav::calibration;

namespace {

// Keeps the first `positions` static segments (and the rotations between them).
CalibrationSession firstPositions(CalibrationSession s, int positions) {
  int seen = 0;
  std::size_t keep = 0;
  while (keep < s.segments.size() && seen < positions) seen += s.segments[keep++].kind == SegmentKind::kStatic;
  s.segments.resize(keep);
  return s;
}

}  // namespace

TEST_CASE("calibration: too few positions is an error", "[bad]") {
  const SimulatedSession sim = simulateSession(calib_test::table1Config(11));
  CHECK_THROWS_WITH(calibrateArray(firstPositions(sim.session, 5)), Catch::Contains("too few usable static positions"));
  CalibrationSession no_normals = firstPositions(sim.session, 6);
  for (auto& g : no_normals.segments) g.has_normal = false;
  CHECK_THROWS_WITH(calibrateArray(no_normals), Catch::Contains("too few usable static positions"));
}

TEST_CASE("calibration: coplanar gravity directions are an error", "[bad]") {
  SessionSimConfig c = calib_test::table1Config(12);
  for (int k = 0; k < 10; ++k) c.custom_normals.emplace_back(std::cos(0.6 * k), std::sin(0.6 * k), 0.0);
  c.max_twist = 0.0;
  CHECK_THROWS_WITH(calibrateArray(simulateSession(c).session), Catch::Contains("degenerate orientations"));
}

TEST_CASE("calibration: a static label over motion flags that position", "[bad]") {
  const SimulatedSession sim = simulateSession(calib_test::table1Config(13));
  CalibrationSession s = sim.session;
  // Static segment 6 (position 3) extended 0.4 s into the next rotation.
  REQUIRE(s.segments[6].kind == SegmentKind::kStatic);
  REQUIRE(s.segments[7].kind == SegmentKind::kRotation);
  s.segments[6].end += 400'000'000;
  s.segments[7].start += 400'000'000;
  const CalibrationResult r = calibrateArray(s);
  REQUIRE(r.positions.size() == 20);
  CHECK_THAT(r.positions[3].flag, Catch::Contains("moved") && Catch::Contains("IMU0 "));
  CHECK(r.used_positions == 19);
  // The rotations before and after position 3 are integrated as one: 18 of 19 kept.
  CHECK(r.used_rotations == 18);
  CHECK_THAT(r.positions[3].rotation_flag, Catch::Contains("integrated through"));
  const GroupErrors e = compareCalibrations(r.estimate, sim.effective);
  CHECK(e.at("accel_scale") < 2e-4);
  CHECK(e.at("gyro_scale") < 3e-4);
}

TEST_CASE("calibration: saturated samples flag their positions or fail", "[bad]") {
  SessionSimConfig c = calib_test::table1Config(14);
  c.noise.accel.range = 9.0;  // m/s^2: clips axes close to the vertical
  const SimulatedSession sim = simulateSession(c);
  int flagged = 0;
  try {
    const CalibrationResult r = calibrateArray(sim.session);
    for (const auto& p : r.positions) flagged += p.flag.find("saturated") != std::string::npos;
    CHECK(flagged > 0);
    CHECK(r.used_positions + flagged == 20);
  } catch (const CalibrationError& e) {
    CHECK_THAT(e.what(), Catch::Contains("saturated") || Catch::Contains("rotations"));
  }
}

// Largest change of IMU j's gyro mean between the halves of a segment, in
// units of its noise (the check before #19: drift-sensitive).
double halfMeanChange(const CalibrationSession& s, const SessionSegment& g, int j) {
  std::vector<Eigen::Vector3d> w;
  for (const auto& m : s.imu[j]) {
    if (m.t > g.start && m.t <= g.end) w.push_back(m.gyro);
  }
  const std::size_t n = w.size(), h = n / 2;
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
  double d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    (i < h ? first : second) += w[i];
    if (i > 0) d2 += (w[i] - w[i - 1]).squaredNorm();
  }
  const double sigma = std::sqrt(d2 / (6.0 * static_cast<double>(n - 1)));
  return (second / static_cast<double>(n - h) - first / static_cast<double>(h)).cwiseAbs().maxCoeff() /
         (sigma * 2.0 / std::sqrt(static_cast<double>(n)));
}

TEST_CASE("calibration: gyro bias drift 30x the MEMS model flags no position as moved, 3 seeds", "[bad][position-check]") {
  for (std::uint64_t seed = 15; seed <= 17; ++seed) {
    SessionSimConfig c = calib_test::table1Config(seed);
    c.dwell = 25.0;
    c.noise.gyro.bias_instability *= 30.0;  // 300 deg/h
    c.noise.gyro.bias_correlation_time = 30.0;
    const SimulatedSession sim = simulateSession(c);
    int drifting = 0;
    for (const auto& g : sim.session.segments) {
      for (int j = 0; j < 5 && g.kind == SegmentKind::kStatic; ++j) drifting += halfMeanChange(sim.session, g, j) > 6.0;
    }
    WARN("seed " << seed << ": " << drifting << " of 100 (position, IMU) pairs with gyro half means > 6 sigma apart");
    CHECK(drifting >= 10);
    const CalibrationResult r = calibrateArray(sim.session);
    for (const auto& p : r.positions) {
      INFO("seed " << seed << " position " << p.start << " s: " << p.flag);
      CHECK(p.flag.find("moved") == std::string::npos);
    }
    CHECK(r.used_rotations >= 18);
  }
}
