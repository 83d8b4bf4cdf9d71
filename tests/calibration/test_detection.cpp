// Sessions without `segments:`: the static positions and rotations found by
// detectSegments against the simulator's labels, and the calibration from
// them against the one from the given labels.
#include <catch2/catch.hpp>
#include <cmath>

#include "imanav/calibration/segment_detection.hpp"
#include "support.hpp"

using namespace imanav::calibration;
using imanav::toSeconds;

namespace {

CalibrationSession withoutNormals(CalibrationSession s) {
  for (auto& g : s.segments) g.has_normal = false;
  return s;
}

// Every detected position inside one given position, its ends within `slack` of that position's ends.
void checkMatches(const CalibrationSession& given, const DetectedSegments& d, double slack) {
  std::vector<const SessionSegment*> statics;
  for (const auto& g : given.segments) {
    if (g.kind == SegmentKind::kStatic) statics.push_back(&g);
  }
  REQUIRE(d.positions == static_cast<int>(statics.size()));
  CHECK(d.rotations == d.positions - 1);
  int k = 0;
  double worst = 0.0;
  for (const auto& g : d.segments) {
    if (g.kind != SegmentKind::kStatic) continue;
    const SessionSegment& t = *statics[k++];
    CHECK(g.start >= t.start);
    CHECK(g.end <= t.end);
    worst = std::max({worst, toSeconds(g.start - t.start), toSeconds(t.end - g.end)});
  }
  WARN("largest distance of a detected position end from the given one: " << worst << " s");
  CHECK(worst < slack);
}

}  // namespace

TEST_CASE("calibration: static positions found without segments match the given ones, 3 seeds", "[detection]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const SimulatedSession sim = simulateSession(calib_test::table1Config(seed));
    CalibrationSession s = sim.session;
    s.segments.clear();
    const DetectedSegments d = detectSegments(s);
    INFO("seed " << seed << ": " << d.summary);
    checkMatches(sim.session, d, 1.0);
    CHECK(d.summary.find("found 20 static positions") == 0);
  }
}

TEST_CASE("calibration: detection at 62.5 Hz, 25 s dwells, 3 s rotations, 10x bias instability", "[detection]") {
  SessionSimConfig c = calib_test::table1Config(5);
  c.imu_rate = 62.5;
  c.dwell = 25.0;
  c.rotation_time = 3.0;
  c.noise.gyro.bias_instability *= 10.0;
  c.noise.accel.bias_instability *= 10.0;
  const SimulatedSession sim = simulateSession(c);
  CalibrationSession s = sim.session;
  s.segments.clear();
  checkMatches(sim.session, detectSegments(s), 1.5);
}

TEST_CASE("calibration: detected segments calibrate as accurately as given ones, 3 seeds", "[detection]") {
  GroupErrors worst_given, worst_found;
  for (std::uint64_t seed = 6; seed <= 8; ++seed) {
    const SimulatedSession sim = simulateSession(calib_test::table1Config(seed));
    const CalibrationSession given = withoutNormals(sim.session);
    CalibrationSession found = sim.session;
    found.segments.clear();
    const CalibrationResult a = calibrateArray(given), b = calibrateArray(found);
    CHECK_FALSE(a.segments_detected);
    REQUIRE(b.segments_detected);
    CHECK(b.used_positions == 20);
    CHECK(b.used_rotations == 19);
    const auto truth = calib_test::inReferenceAccelFrame(sim.effective);
    const GroupErrors ea = compareCalibrations(a.estimate, truth), eb = compareCalibrations(b.estimate, truth);
    WARN("seed " << seed << " given    " << groupErrorsJson(ea) << "\n         detected " << groupErrorsJson(eb));
    for (const auto& [k, v] : ea) worst_given[k] = std::max(worst_given[k], v);
    for (const auto& [k, v] : eb) worst_found[k] = std::max(worst_found[k], v);
    CHECK(eb.at("accel_scale") < 2e-4);
    CHECK(eb.at("gyro_scale") < 2e-4);
    CHECK(eb.at("misalignment") < 2e-4);
    CHECK(eb.at("gyro_nonorth") < 2e-4);
    CHECK(eb.at("gyro_bias") < 1e-4);
  }
  for (const auto& [group, err] : worst_found) {
    INFO(group << " detected " << err << " given " << worst_given[group]);
    CHECK(err < 1.5 * worst_given[group] + 2e-5);
  }
  WARN("worst over seeds, given " << groupErrorsJson(worst_given) << "\n detected " << groupErrorsJson(worst_found));
}

TEST_CASE("calibration: detection thresholds decide; bad thresholds are an error", "[detection]") {
  const SimulatedSession sim = simulateSession(calib_test::table1Config(9));
  CalibrationSession s = sim.session;
  s.segments.clear();
  s.detection.min_static = 12.0;  // longer than the 10 s dwells
  CHECK(detectSegments(s).positions == 0);
  CHECK_THROWS_WITH(calibrateArray(s), Catch::Contains("too few usable static positions") &&
                                           Catch::Contains("found 0 static positions") &&
                                           Catch::Contains("detection.min_static"));
  s.detection.min_static = 5.0;
  s.detection.gyro_ratio = 0.0;
  CHECK_THROWS_WITH(detectSegments(s), Catch::Contains("gyro_ratio must be positive"));
}

TEST_CASE("calibration: hand tremor needs a larger gyro_ratio, and the error says so", "[detection]") {
  const SimulatedSession sim = simulateSession(calib_test::table1Config(10));
  CalibrationSession s = sim.session;
  s.segments.clear();
  // 0.5 deg/s at 3 Hz about a fixed body axis, in every IMU: ~5x the gyro white noise.
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (auto& imu : s.imu) {
    for (auto& m : imu) m.gyro += 0.5 * M_PI / 180.0 * std::sin(2.0 * M_PI * 3.0 * toSeconds(m.t)) * axis;
  }
  CHECK_THROWS_WITH(calibrateArray(s), Catch::Contains("detection.gyro_ratio"));
  s.detection.gyro_ratio = 10.0;
  const DetectedSegments d = detectSegments(s);
  INFO(d.summary);
  checkMatches(sim.session, d, 1.0);
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.used_positions == 20);
  CHECK(r.used_rotations == 19);
}
