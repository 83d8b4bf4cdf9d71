// The GNSS/INS with sensor error states (15: biases, 21: and scale factors;
// GnssInsFilter) on a simulated car drive with an uncalibrated MEMS IMU and
// an antenna lever arm (car_drive.hpp): inside ten 15 s GNSS outages it must
// come close to an oracle that knows the true turn-on errors, far ahead of
// the paper's 9 states; every filter plugin runs the 21 states.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <string>

#include "car_drive.hpp"
#include "engines.hpp"
#include "imanav/nav/earth.hpp"

using namespace imanav;
using namespace imanav::fusion;
using namespace fusion_test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;

struct DriveRun {
  double outage_hrmse = 0.0;  // horizontal, inside the outages [m]
  double outage_max = 0.0;
  double aided_hrmse = 0.0;   // horizontal, outside them [m]
  SensorCorrection correction;
};

struct RunOptions {
  SensorStates states = SensorStates::kBiases;
  bool oracle = false;        // the true turn-on errors removed from the samples
  bool lever_arm = true;      // the true lever arm configured
  bool outages = true;
  std::string filter = "ukf";
  double interval = 0.0;      // GnssInsConfig::propagation_interval [s]
};

DriveRun runDrive(const CarDrive& d, const RunOptions& o) {
  SingleImuConfig c = singleConfig(d.noise, o.filter);
  c.filter.sensors.states = o.states;
  c.filter.propagation_interval = o.interval;
  if (o.lever_arm) c.filter.lever_arm = d.lever_arm;
  if (o.oracle) c.calibration = d.errors;
  SingleImuEngine engine(c);
  engine.initialize(d.truth.front().nav, carDriveStartSigma());
  const std::vector<Window> windows = carDriveOutages();
  auto inOutage = [&](double t) { return inWindows(windows, t); };
  double sum_out = 0.0, sum_aided = 0.0;
  std::size_t n_out = 0, n_aided = 0, gi = 0;
  DriveRun r;
  for (std::size_t k = 0; k < d.imu.size(); ++k) {
    engine.addImu(d.imu[k]);
    if (k > 0) {
      const nav::NavState& x = engine.solution();
      const nav::NavState& truth = d.truth[k].nav;
      const Eigen::Vector3d e = nav::llhDeltaToEnu(truth.llh, x.llh - truth.llh);
      const double h2 = e.head<2>().squaredNorm();
      if (o.outages && inOutage(toSeconds(truth.t))) {
        sum_out += h2;
        ++n_out;
        r.outage_max = std::max(r.outage_max, std::sqrt(h2));
      } else {
        sum_aided += h2;
        ++n_aided;
      }
    }
    // Fixes stamped before the next epoch (3.7 ms after this one).
    const Timestamp next = k + 1 < d.imu.size() ? d.imu[k + 1].t : d.imu[k].t + 1;
    while (gi < d.gnss.size() && d.gnss[gi].t < next) {
      const nav::GnssMeasurement& fix = d.gnss[gi++];
      if (!(o.outages && inOutage(toSeconds(fix.t)))) engine.addGnss(fix);
    }
  }
  r.outage_hrmse = n_out ? std::sqrt(sum_out / n_out) : 0.0;
  r.aided_hrmse = std::sqrt(sum_aided / n_aided);
  r.correction = engine.sensorCorrection();
  return r;
}

}  // namespace

TEST_CASE("sensor states: the 15- and 21-state GNSS/INS come close to the oracle in outages", "[fusion][sensor_states]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    const CarDrive d = makeCarDrive({seed});
    const DriveRun nav9 = runDrive(d, {SensorStates::kNone});
    const DriveRun b15 = runDrive(d, {SensorStates::kBiases});
    const DriveRun s21 = runDrive(d, {SensorStates::kBiasesAndScales});
    const DriveRun oracle = runDrive(d, {SensorStates::kBiasesAndScales, true});
    INFO("seed " << seed << ": outage horizontal RMSE 9 states " << nav9.outage_hrmse << " m, 15 " << b15.outage_hrmse
                 << " m, 21 " << s21.outage_hrmse << " m, oracle " << oracle.outage_hrmse << " m; aided "
                 << nav9.aided_hrmse << " / " << b15.aided_hrmse << " / " << s21.aided_hrmse << " / "
                 << oracle.aided_hrmse << " m");
    const Eigen::Vector3d gyro_error = (s21.correction.gyro_bias - d.errors.gyro.bias) / kDegPerHour;
    const Eigen::Vector3d accel_error = (s21.correction.accel_bias - d.errors.accel.bias) / 9.80665e-3;
    INFO("21 states, bias left: gyro " << gyro_error.transpose() << " deg/h, accel " << accel_error.transpose()
                                       << " mg; gyro scale " << (s21.correction.gyro_scale.transpose() * 1e6)
                                       << " ppm");
    CHECK(s21.outage_hrmse < 1.5 * oracle.outage_hrmse);
    CHECK(b15.outage_hrmse < 2.0 * oracle.outage_hrmse);
    CHECK(nav9.outage_hrmse > 2.0 * b15.outage_hrmse);
    // The turn-on gyro biases (300, -200, 150 deg/h) are learnt.
    CHECK(gyro_error.norm() < 30.0);
    CHECK(accel_error.head<2>().norm() < 3.0);
  }
}

TEST_CASE("sensor states: every filter plugin runs the 21 states", "[fusion][sensor_states]") {
  const CarDrive d = makeCarDrive({4});
  const DriveRun ukf = runDrive(d, {SensorStates::kBiasesAndScales});
  for (const char* filter : {"ekf", "ckf", "srukf"}) {
    RunOptions o{SensorStates::kBiasesAndScales};
    o.filter = filter;
    const DriveRun r = runDrive(d, o);
    INFO(std::setprecision(10) << filter << ": outage horizontal RMSE " << r.outage_hrmse << " m (ukf " << ukf.outage_hrmse << " m), aided "
                << r.aided_hrmse << " m");
    CHECK(std::isfinite(r.outage_hrmse));
    // The error-state model is close to linear over a step: the filters agree.
    CHECK(r.outage_hrmse == Approx(ukf.outage_hrmse).epsilon(0.05));
    CHECK(r.aided_hrmse < 0.05);
  }
}

TEST_CASE("sensor states: the covariance propagated every 0.05 s keeps the outage accuracy", "[fusion][sensor_states]") {
  // 5 IMU steps per propagation at 100 Hz (the plugins' default), against
  // every step; and 0.25 s, a propagation per fix, as a bound on the effect.
  for (std::uint64_t seed : {1, 2}) {
    const CarDrive d = makeCarDrive({seed});
    for (SensorStates states : {SensorStates::kBiases, SensorStates::kBiasesAndScales}) {
      RunOptions o{states};
      const DriveRun every = runDrive(d, o);
      o.interval = 0.05;
      const DriveRun joined = runDrive(d, o);
      o.interval = 0.25;
      const DriveRun per_fix = runDrive(d, o);
      INFO("seed " << seed << ", " << toString(states) << ": outage horizontal RMSE every step " << every.outage_hrmse
                   << " m, every 0.05 s " << joined.outage_hrmse << " m, every 0.25 s " << per_fix.outage_hrmse
                   << " m; aided " << every.aided_hrmse << " / " << joined.aided_hrmse << " / " << per_fix.aided_hrmse);
      CHECK(joined.outage_hrmse == Approx(every.outage_hrmse).epsilon(0.02));
      CHECK(joined.aided_hrmse == Approx(every.aided_hrmse).epsilon(0.02));
      CHECK(per_fix.outage_hrmse == Approx(every.outage_hrmse).epsilon(0.10));
      const Eigen::Vector3d gyro_diff = (joined.correction.gyro_bias - every.correction.gyro_bias) / kDegPerHour;
      CHECK(gyro_diff.norm() < 5.0);  // deg/h, of turn-on biases of hundreds
    }
  }
}

TEST_CASE("sensor states: the lever arm moves the solution from the antenna to the IMU", "[fusion][sensor_states]") {
  const CarDrive d = makeCarDrive({5});
  RunOptions with{SensorStates::kBiases};
  with.outages = false;
  RunOptions without = with;
  without.lever_arm = false;
  const DriveRun a = runDrive(d, with), b = runDrive(d, without);
  INFO("horizontal RMSE of the IMU position with every fix: lever arm configured " << a.aided_hrmse << " m, not "
                                                                                   << b.aided_hrmse << " m");
  CHECK(a.aided_hrmse < 0.03);
  CHECK(b.aided_hrmse > 0.5);  // the 1.2 m forward offset, turning with the car
}

TEST_CASE("sensor states: an aligned start is at the IMU, not at the antenna", "[fusion][sensor_states]") {
  const CarDrive d = makeCarDrive({2});
  SingleImuConfig c = singleConfig(d.noise, "ukf");
  c.filter.sensors.states = SensorStates::kBiasesAndScales;
  c.filter.lever_arm = d.lever_arm;  // 1.24 m horizontal
  c.alignment = nav::AlignmentConfig{};
  SingleImuEngine engine(c);
  std::size_t gi = 0;
  for (std::size_t k = 0; k < d.imu.size() && !engine.initialized(); ++k) {
    engine.addImu(d.imu[k]);
    const Timestamp next = k + 1 < d.imu.size() ? d.imu[k + 1].t : d.imu[k].t + 1;
    while (gi < d.gnss.size() && d.gnss[gi].t < next && !engine.initialized()) engine.addGnss(d.gnss[gi++]);
  }
  REQUIRE(engine.initialized());
  const nav::NavState& x = engine.solution();
  const auto k = static_cast<std::size_t>(std::llround(toSeconds(x.t) * 100.0));
  REQUIRE(d.truth.at(k).nav.t == x.t);
  const Eigen::Vector3d e = nav::llhDeltaToEnu(d.truth[k].nav.llh, x.llh - d.truth[k].nav.llh);
  INFO("aligned at " << toSeconds(x.t) << " s, position error E N U " << e.transpose() << " m");
  CHECK(toSeconds(x.t) > d.static_s);
  CHECK(e.head<2>().norm() < 0.1);
  CHECK(std::abs(e.z()) < 0.15);
}
