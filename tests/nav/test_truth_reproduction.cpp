// Step 7 checks: error-free generator output through the mechanization, and
// the Table 1 errors of IMU0 with and without calibration.
#include <catch2/catch.hpp>
#include <cmath>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::io;
using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

std::string path(const char* rel) { return std::string(IMANAV_SOURCE_DIR) + "/" + rel; }

ImuMeasurement asMeasurement(const TruthSample& s) {
  ImuMeasurement m;
  m.t = s.nav.t;
  m.gyro = s.w_ib_b;
  m.accel = s.f_b;
  return m;
}

struct RunError {
  Vector3d final_enu = Vector3d::Zero();
  double max_position = 0.0, max_attitude = 0.0, final_attitude = 0.0;
};

template <typename Transform>
RunError run(const std::vector<TruthSample>& truth, Transform&& transform) {
  Strapdown sd;
  sd.initialize(truth.front().nav);
  RunError r;
  for (const TruthSample& s : truth) {
    const StrapdownStatus st = sd.update(transform(asMeasurement(s)));
    REQUIRE((st == StrapdownStatus::kUpdated || st == StrapdownStatus::kPrimed));
    const Vector3d d = llhDeltaToEnu(s.nav.llh, sd.state().llh - s.nav.llh);
    r.max_position = std::max(r.max_position, d.norm());
    r.max_attitude = std::max(r.max_attitude, attitudeError(sd.state().q_nb, s.nav.q_nb).norm());
    r.final_enu = d;
  }
  r.final_attitude = attitudeError(sd.state().q_nb, truth.back().nav.q_nb).norm();
  return r;
}

std::vector<TruthSample> firstSeconds(double seconds) {
  MotionDefinition def = loadMotionDefinition(path("configs/motion/paper-flight.yaml"));
  // The paper flight starts with 20 s of cruise; keep the first `seconds`.
  def.segments.resize(1);
  REQUIRE(def.segments[0].type == SegmentType::kCruise);
  def.segments[0].duration = seconds;
  return generateTrajectory(def);
}

}  // namespace

TEST_CASE("truth: error-free paper flight is reproduced by the mechanization over 600 s", "[truth]") {
  const std::vector<TruthSample> truth = generateTrajectory(loadMotionDefinition(path("configs/motion/paper-flight.yaml")));
  REQUIRE(truth.size() == 60001);
  const RunError r = run(truth, [](const ImuMeasurement& m) { return m; });
  WARN("600 s reproduction: final position error " << r.final_enu.norm() << " m (max " << r.max_position
                                                    << "), final attitude error " << r.final_attitude << " rad (max "
                                                    << r.max_attitude << ")");
  // Requirement of the brief.
  CHECK(r.final_enu.norm() < 0.1);
  CHECK(r.max_attitude < 1e-4);
  // Regression bounds: measured ~3e-5 m and ~2e-10 rad; a missing second-order
  // velocity term alone costs ~2e-2 m, so 1e-3 m / 1e-8 rad detect it.
  CHECK(r.max_position < 1e-3);
  CHECK(r.max_attitude < 1e-8);
}

TEST_CASE("truth: the reproduction check is sensitive to the earth model", "[truth]") {
  // Dropping the earth rate from the gyro data must break the reproduction:
  // proves the truth really contains w_ie and the test can fail.
  const std::vector<TruthSample> truth = firstSeconds(120);
  const RunError r = run(truth, [&](const ImuMeasurement& m) {
    ImuMeasurement out = m;
    const TruthSample& s = truth[static_cast<std::size_t>(m.t / 10'000'000)];
    out.gyro -= s.nav.q_nb.conjugate() * earthRateEnu(s.nav.llh.x());
    return out;
  });
  CHECK(r.final_enu.norm() > 1.0);
}

TEST_CASE("truth: error-free static IMU stays put for 600 s", "[truth]") {
  const std::vector<TruthSample> truth = generateTrajectory(loadMotionDefinition(path("configs/motion/static.yaml")));
  const RunError r = run(truth, [](const ImuMeasurement& m) { return m; });
  WARN("static 600 s: position error " << r.final_enu.norm() << " m, attitude " << r.final_attitude << " rad");
  CHECK(r.max_position < 1e-5);
  CHECK(r.max_attitude < 1e-10);
}

TEST_CASE("truth: Table 1 errors of IMU0 over 10 s, uncorrected and calibrated", "[truth]") {
  const std::vector<TruthSample> truth = firstSeconds(10);
  const ImuArrayCalibration cal = loadImuArrayCalibration(path("configs/calibration/paper-table1.yaml"));
  const ImuDeterministicErrors& imu0 = cal.imus[0];
  const ImuCalibrator calibrator(imu0);
  const RunError raw = run(truth, [&](const ImuMeasurement& m) { return applyDeterministicErrors(m, imu0); });
  const RunError corrected =
      run(truth, [&](const ImuMeasurement& m) { return calibrator.apply(applyDeterministicErrors(m, imu0)); });
  WARN("IMU0 10 s east drift: uncorrected " << raw.final_enu.x() << " m (ENU " << raw.final_enu.transpose()
                                            << "), corrected " << corrected.final_enu.x() << " m");
  CHECK(raw.final_enu.x() > 10.0);  // far east
  CHECK(raw.final_enu.head<2>().norm() > 20.0);
  CHECK(corrected.final_enu.norm() < 0.01);  // centimetres
  CHECK(corrected.final_enu.norm() < 1e-4);  // in fact the inverse is exact: only rounding remains

  // With the default MEMS noise on top of the calibrated data (noise is not
  // calibrated out): RMS over 20 seeds. Measured RMS over 200 seeds: 0.12 m
  // east; the 20-seed RMS lies in [0.05, 0.3] m with probability > 1 - 1e-4.
  const ImuNoiseModel noise = loadImuNoiseModel(path("configs/calibration/mems-noise.yaml"));
  double sum2 = 0.0;
  const int seeds = 20;
  for (int seed = 0; seed < seeds; ++seed) {
    ImuSimulator sim(imu0, noise, 1000 + static_cast<std::uint64_t>(seed));
    const RunError r = run(truth, [&](const ImuMeasurement& m) { return calibrator.apply(sim.apply(m, 0.01)); });
    sum2 += r.final_enu.x() * r.final_enu.x();
  }
  const double rms = std::sqrt(sum2 / seeds);
  WARN("IMU0 10 s east error, calibrated + MEMS noise: RMS " << rms << " m over " << seeds << " seeds");
  CHECK(rms > 0.05);
  CHECK(rms < 0.3);
}
