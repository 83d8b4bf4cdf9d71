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
  CHECK_THAT(r.positions[3].flag, Catch::Contains("moved"));
  CHECK(r.used_positions == 19);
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
