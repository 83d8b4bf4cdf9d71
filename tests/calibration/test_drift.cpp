// The 10 s east drift of IMU0 (as tests/nav/test_truth_reproduction.cpp)
// corrected with the estimated calibration vs the true one, same noise.
#include <catch2/catch.hpp>
#include <cmath>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"
#include "imanav/nav/trajectory.hpp"
#include "support.hpp"

using namespace imanav;
using namespace imanav::io;
using namespace imanav::nav;

namespace {

double eastAfter(const std::vector<TruthSample>& truth, const ImuDeterministicErrors& e, const ImuNoiseModel& noise,
                 std::uint64_t seed, const ImuCalibrator& cal) {
  ImuSimulator sim(e, noise, seed);
  Strapdown sd;
  sd.initialize(truth.front().nav);
  for (const TruthSample& s : truth) {
    ImuMeasurement m;
    m.t = s.nav.t;
    m.gyro = s.w_ib_b;
    m.accel = s.f_b;
    sd.update(cal.apply(sim.apply(m, 0.01)));
  }
  return llhDeltaToEnu(truth.back().nav.llh, sd.state().llh - truth.back().nav.llh).x();
}

}  // namespace

TEST_CASE("calibration: IMU0 10 s east drift with the estimate within twice that with the truth", "[drift]") {
  MotionDefinition def = loadMotionDefinition(calib_test::sourcePath("configs/motion/paper-flight.yaml"));
  def.segments.resize(1);
  def.segments[0].duration = 10.0;
  const std::vector<TruthSample> truth = generateTrajectory(def);
  double true2 = 0.0, est2 = 0.0;
  const int seeds = 6;
  for (int k = 0; k < seeds; ++k) {
    const auto sim = calibration::simulateSession(calib_test::table1Config(31 + k));
    const calibration::CalibrationResult r = calibration::calibrateArray(sim.session);
    const ImuNoiseModel noise = calib_test::table1Config(0).noise;
    const double t = eastAfter(truth, sim.truth.imus[0], noise, 1000 + k, ImuCalibrator(sim.truth.imus[0]));
    const double e = eastAfter(truth, sim.truth.imus[0], noise, 1000 + k, ImuCalibrator(r.estimate.imus[0]));
    true2 += t * t;
    est2 += e * e;
  }
  const double rms_true = std::sqrt(true2 / seeds), rms_est = std::sqrt(est2 / seeds);
  WARN("IMU0 10 s east error RMS over " << seeds << " seeds: true calibration " << rms_true << " m, estimated "
                                        << rms_est << " m");
  CHECK(rms_est < 2.0 * rms_true);
}
