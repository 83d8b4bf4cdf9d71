// Vehicle constraints (vehicle_constraints.hpp): the NHC Jacobian against
// finite differences of the vehicle-frame velocity in the error convention,
// the standstill detector on a simulated drive, the failure paths, and the
// GNSS/INS of a car with an uncalibrated MEMS IMU in long GNSS outages with
// and without NHC and ZUPT.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "alloc_counter.hpp"
#include "car_drive.hpp"
#include "engines.hpp"
#include "imanav/fusion/vehicle_constraints.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

using namespace imanav;
using namespace imanav::fusion;
using namespace fusion_test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The truth implied by the error state x of a nominal (every error computed
// minus true; C_b^n,est = exp(-[phi x]) C_b^n, so q_true = q(phi) q_est) and
// the true angular rate behind the compensated w (w = w_true + eps + diag(w) dK_G).
struct TruthOf {
  nav::NavState nav;
  Eigen::Vector3d w;
};

TruthOf truthOf(const nav::NavState& est, const Eigen::Vector3d& w, const filters::StateVector& x) {
  TruthOf t{est, w};
  t.nav.q_nb = (nav::quatFromRotationVector(x.head<3>()) * est.q_nb).normalized();
  t.nav.vel_enu = est.vel_enu - x.segment<3>(3);
  if (x.size() > 9) t.w -= x.segment<3>(9);
  if (x.size() > 15) t.w -= w.cwiseProduct(x.segment<3>(15));
  return t;
}

}  // namespace

TEST_CASE("vehicle constraints: the NHC H is the derivative of the vehicle-frame velocity", "[fusion][vehicle]") {
  nav::NavState est;
  est.q_nb = nav::quatFromEuler(nav::EulerAngles{-60.0 * kDeg, 4.0 * kDeg, -7.0 * kDeg});
  est.vel_enu = Eigen::Vector3d(-9.5, 6.0, 0.4);
  est.llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  const Eigen::Vector3d w(0.05, -0.02, 0.3);
  const Eigen::Matrix3d c_bv = nav::dcmFromEuler(nav::EulerAngles{12.0 * kDeg, -3.0 * kDeg, 2.0 * kDeg});
  const Eigen::Vector3d lever(0.2, -1.5, -0.4);
  constexpr int kRows[2] = {0, 2};
  for (int dim : {9, 15, 21}) {
    ConstraintMeasurement m;
    nhcMeasurement(est, w, c_bv, lever, dim, 0.1, m);
    REQUIRE(m.H.rows() == 2);
    REQUIRE(m.H.cols() == dim);
    const Eigen::Vector3d v_est = vehicleVelocity(est, w, c_bv, lever);
    CHECK(m.z(0) == Approx(v_est.x()));
    CHECK(m.z(1) == Approx(v_est.z()));
    // Central differences of z(x) = v^v(est) - v^v(truth(x)) about x = 0.
    for (int j = 0; j < dim; ++j) {
      const double h = j < 3 ? 1e-6 : 1e-5;
      filters::StateVector x = filters::StateVector::Zero(dim);
      x(j) = h;
      const TruthOf tp = truthOf(est, w, x);
      x(j) = -h;
      const TruthOf tm = truthOf(est, w, x);
      const Eigen::Vector3d dp = v_est - vehicleVelocity(tp.nav, tp.w, c_bv, lever);
      const Eigen::Vector3d dm = v_est - vehicleVelocity(tm.nav, tm.w, c_bv, lever);
      const Eigen::Vector3d numeric = (dp - dm) / (2.0 * h);
      for (int k = 0; k < 2; ++k) {
        INFO("dim " << dim << ", row " << k << ", state " << j);
        CHECK(m.H(k, j) == Approx(numeric(kRows[k])).margin(1e-7).epsilon(1e-5));
      }
    }
    // The attitude columns are not trivial (the sign is what the test is about).
    CHECK(m.H.block(0, 0, 2, 3).norm() > 1.0);
  }
}

TEST_CASE("vehicle constraints: ZUPT H picks the velocity error (6 and 9+ states)", "[fusion][vehicle]") {
  nav::NavState est;
  est.vel_enu = Eigen::Vector3d(0.03, -0.02, 0.01);
  for (int dim : {6, 9, 15, 21}) {
    ConstraintMeasurement m;
    zuptMeasurement(est, dim, 0.02, m);
    const int o = dim >= 9 ? 3 : 0;
    CHECK(m.H.rows() == 3);
    CHECK(m.H.cols() == dim);
    CHECK(m.H.block(0, o, 3, 3).isIdentity());
    CHECK(m.H.norm() == Approx(std::sqrt(3.0)));
    CHECK((m.z - est.vel_enu).norm() == 0.0);
    CHECK(m.R(1, 1) == Approx(0.02 * 0.02));
  }
  VehicleConstraintsConfig nhc;
  nhc.nhc = true;
  CHECK_THROWS_WITH(VehicleConstraints(nhc, 6), Catch::Contains("attitude states"));
  VehicleConstraintsConfig zupt;
  zupt.zupt = true;
  CHECK_NOTHROW(VehicleConstraints(zupt, 6));
}

TEST_CASE("vehicle constraints: the standstill detector finds the stops and not the drive", "[fusion][vehicle]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    CarDriveOptions o{seed};
    o.stop_s = 20.0;
    o.vibration = true;
    const CarDrive d = makeCarDrive(o);
    StandstillDetector detector{StandstillConfig{}};
    const double window = detector.config().window;
    std::size_t static_n = 0, static_hit = 0, moving_n = 0, moving_hit = 0;
    double max_speed_detected = 0.0;
    for (std::size_t k = 0; k < d.imu.size(); ++k) {
      const nav::NavState& x = d.truth[k].nav;
      const bool still = detector.add(d.imu[k], nav::normalGravity(x.llh.x(), x.llh.z()));
      const double t = toSeconds(x.t), speed = x.vel_enu.norm();
      if (still) max_speed_detected = std::max(max_speed_detected, speed);
      // A standstill a full window in: the start and the stop.
      const bool truly_static = (t >= window && t < d.static_s) || (t >= d.stop_start + window && t < d.stop_end);
      if (truly_static) {
        ++static_n;
        static_hit += still;
      }
      if (speed > 0.5) {
        ++moving_n;
        moving_hit += still;
      }
    }
    INFO("seed " << seed << ": standstill found at " << static_hit << " of " << static_n << " static epochs, "
                 << moving_hit << " of " << moving_n << " epochs above 0.5 m/s; fastest detected " << max_speed_detected
                 << " m/s");
    CHECK(static_n > 4000);
    CHECK(static_hit > 0.99 * static_n);
    CHECK(moving_hit == 0);
    CHECK(max_speed_detected < 0.5);
  }
  // Without road vibration the IMU alone cannot tell a smooth cruise from a
  // standstill: why the ZUPT also needs the solution's speed (zupt_max_speed).
  const CarDrive smooth = makeCarDrive({1});
  StandstillDetector detector{StandstillConfig{}};
  std::size_t cruise_hits = 0;
  for (std::size_t k = 0; k < smooth.imu.size(); ++k) {
    const nav::NavState& x = smooth.truth[k].nav;
    if (detector.add(smooth.imu[k], nav::normalGravity(x.llh.x(), x.llh.z())) && x.vel_enu.norm() > 5.0) ++cruise_hits;
  }
  CHECK(cruise_hits > 100);
}

TEST_CASE("vehicle constraints: a failed update is reported and keeps the state", "[fusion][vehicle]") {
  GnssInsConfig g;
  GnssInsFilter filter(g, filterFactory("ukf")());
  nav::NavState x;
  x.llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  x.vel_enu = Eigen::Vector3d(10.0, 0.0, 0.0);
  REQUIRE(filter.reset(x.llh).ok());
  const filters::StateMatrix p0 = filter.covariance();
  VehicleConstraintsConfig c;
  c.nhc = true;
  VehicleConstraints vc(c, filter.dim());
  nav::ImuMeasurement m;
  m.t = x.t = 1'000'000'000;
  m.accel = Eigen::Vector3d(0, 0, 9.8);
  x.vel_enu.y() = NAN;  // a NaN speed fails the speed test: nothing applied
  VehicleConstraintStep s = vc.apply(filter, x, m, m.accel);
  CHECK_FALSE(s.applied());
  x.vel_enu = Eigen::Vector3d(10.0, 0.0, 0.0);
  x.q_nb.coeffs() << NAN, 0, 0, 1;  // a NaN attitude: a NaN measurement
  s = vc.apply(filter, x, m, m.accel);
  CHECK_FALSE(s.applied());
  CHECK(s.failed);
  CHECK_FALSE(s.status.ok());
  CHECK(vc.counts().failed_updates == 1);
  CHECK(vc.counts().nhc_updates == 0);
  CHECK(filter.covariance() == p0);
  CHECK(filter.error().isZero());
  // A good one is applied, and only when due (nhc_period).
  x.q_nb = nav::quatFromEuler(nav::EulerAngles{90.0 * kDeg, 0.0, 0.0});
  m.t = x.t = 1'500'000'000;
  s = vc.apply(filter, x, m, m.accel);
  CHECK(s.nhc);
  CHECK(vc.counts().nhc_updates == 1);
  CHECK(filter.covariance()(5, 5) < p0(5, 5));
  m.t = x.t = 1'510'000'000;
  CHECK_FALSE(vc.apply(filter, x, m, m.accel).applied());
}

namespace {

struct VehicleRun {
  double outage_hrmse = 0.0;  // horizontal, inside the outages [m]
  double outage_max = 0.0;
  double aided_hrmse = 0.0;   // horizontal, with GNSS from 10 s after an outage on [m]
  double stop_drift = 0.0;    // horizontal error accumulated during the stop (inside an outage) [m]
  VehicleConstraintCounts counts;
  std::ostringstream transitions;  // "on 1.00 off 30.4 ..." [s]
};

struct VehicleOptions {
  SensorStates states = SensorStates::kBiases;
  std::optional<VehicleConstraintsConfig> vehicle{};
};

// Three 60 s outages; the middle one has the stop inside (181-201 s).
std::vector<Window> longOutages() { return carDriveOutages(60.0, 60.0, 100.0, 3); }

VehicleRun runVehicle(const CarDrive& d, const VehicleOptions& o) {
  SingleImuConfig c = singleConfig(d.noise, "ukf");
  c.filter.sensors.states = o.states;
  c.filter.lever_arm = d.lever_arm;
  c.vehicle = o.vehicle;
  SingleImuEngine engine(c);
  engine.initialize(d.truth.front().nav, carDriveStartSigma());
  const std::vector<Window> windows = longOutages();
  auto inOutage = [&](double t) { return inWindows(windows, t); };
  auto recovering = [&](double t) {
    for (const Window& w : windows)
      if (t >= w.end && t < w.end + 10.0) return true;
    return false;
  };
  // The stop's error drift, from a window after it starts to its end.
  const double stop_from = d.stop_start + 2.0, stop_to = d.stop_end;
  Eigen::Vector2d e_stop = Eigen::Vector2d::Zero();
  double sum_out = 0.0, sum_aided = 0.0;
  std::size_t n_out = 0, n_aided = 0, gi = 0;
  VehicleRun r;
  for (std::size_t k = 0; k < d.imu.size(); ++k) {
    engine.addImu(d.imu[k]);
    const VehicleConstraintStep& step = engine.lastConstraintStep();
    if (step.standstill_started) r.transitions << " on " << toSeconds(step.t);
    if (step.standstill_ended) r.transitions << " off " << toSeconds(step.t);
    if (k > 0) {
      const nav::NavState& x = engine.solution();
      const nav::NavState& truth = d.truth[k].nav;
      const double t = toSeconds(truth.t);
      const Eigen::Vector2d e = nav::llhDeltaToEnu(truth.llh, x.llh - truth.llh).head<2>();
      const double h2 = e.squaredNorm();
      if (d.stop_end > 0.0 && std::abs(t - stop_from) < 0.005) e_stop = e;
      if (d.stop_end > 0.0 && std::abs(t - stop_to) < 0.005) r.stop_drift = (e - e_stop).norm();
      if (inOutage(t)) {
        sum_out += h2;
        ++n_out;
        r.outage_max = std::max(r.outage_max, std::sqrt(h2));
      } else if (!recovering(t)) {
        sum_aided += h2;
        ++n_aided;
      }
    }
    const Timestamp next = k + 1 < d.imu.size() ? d.imu[k + 1].t : d.imu[k].t + 1;
    while (gi < d.gnss.size() && d.gnss[gi].t < next) {
      const nav::GnssMeasurement& fix = d.gnss[gi++];
      if (!inOutage(toSeconds(fix.t))) engine.addGnss(fix);
    }
  }
  r.outage_hrmse = std::sqrt(sum_out / static_cast<double>(n_out));
  r.aided_hrmse = std::sqrt(sum_aided / static_cast<double>(n_aided));
  if (const VehicleConstraints* vc = engine.vehicleConstraints()) r.counts = vc->counts();
  return r;
}

VehicleConstraintsConfig constraints(bool zupt, bool nhc) {
  VehicleConstraintsConfig v;
  v.zupt = zupt;
  v.nhc = nhc;
  return v;
}

}  // namespace

TEST_CASE("vehicle constraints: NHC and ZUPT bound the drift of a MEMS GNSS/INS in 60 s outages",
          "[fusion][vehicle][vehicle_drive]") {
  for (SensorStates states : {SensorStates::kNone, SensorStates::kBiases}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      CarDriveOptions o{seed};
      o.stop_s = 20.0;
      o.vibration = true;
      const CarDrive d = makeCarDrive(o);
      const VehicleRun plain = runVehicle(d, {states});
      const VehicleRun nhc = runVehicle(d, {states, constraints(false, true)});
      const VehicleRun both = runVehicle(d, {states, constraints(true, true)});
      INFO(toString(states) << ", seed " << seed << std::setprecision(4) << ": outage horizontal RMSE without "
                            << plain.outage_hrmse << " m (max " << plain.outage_max << "), NHC " << nhc.outage_hrmse
                            << " m (max " << nhc.outage_max << "), NHC + ZUPT " << both.outage_hrmse << " m (max "
                            << both.outage_max << "); aided " << plain.aided_hrmse << " / " << nhc.aided_hrmse << " / "
                            << both.aided_hrmse << " m; drift during the stop " << plain.stop_drift << " / "
                            << nhc.stop_drift << " / " << both.stop_drift << " m; updates NHC "
                            << both.counts.nhc_updates << ", ZUPT " << both.counts.zupt_updates << " ("
                            << both.counts.zupt_gated << " gated) in " << both.counts.standstills << " standstills:"
                            << both.transitions.str());
      CHECK(nhc.counts.nhc_updates > 1000);
      CHECK(nhc.counts.zupt_updates == 0);
      CHECK(both.counts.failed_updates == 0);
      CHECK(nhc.outage_hrmse < 0.5 * plain.outage_hrmse);
      CHECK(both.outage_hrmse < 0.5 * plain.outage_hrmse);
      if (states == SensorStates::kNone) continue;
      // 15 states (the nodes' default): NHC cuts the outage error by 10-20
      // (measured 0.046-0.090); the ZUPT holds the position during the stop inside the
      // outage (NHC is off below nhc_min_speed) and keeps the aided accuracy.
      CHECK(nhc.outage_hrmse < 0.15 * plain.outage_hrmse);
      CHECK(both.outage_hrmse < 0.15 * plain.outage_hrmse);
      CHECK(both.counts.zupt_updates > 400);
      CHECK(both.stop_drift < 0.2 * nhc.stop_drift);
      CHECK(both.aided_hrmse < 0.1);
      CHECK(nhc.aided_hrmse < 0.1);
    }
  }
}

TEST_CASE("vehicle constraints: NHC with the IMU mounted rotated in the car", "[fusion][vehicle][vehicle_drive]") {
  const nav::EulerAngles mounting{5.0 * kDeg, 3.0 * kDeg, -2.0 * kDeg};  // yaw, pitch, roll of the IMU in the car
  for (std::uint64_t seed : {1, 2, 3}) {
    CarDriveOptions aligned{seed};
    aligned.vibration = true;
    CarDriveOptions rotated = aligned;
    rotated.mounting = mounting;
    const CarDrive a = makeCarDrive(aligned), r = makeCarDrive(rotated);
    VehicleConstraintsConfig configured = constraints(false, true);
    configured.mounting = mounting;
    const VehicleRun plain = runVehicle(r, {SensorStates::kBiases});
    const VehicleRun reference = runVehicle(a, {SensorStates::kBiases, constraints(false, true)});
    const VehicleRun right = runVehicle(r, {SensorStates::kBiases, configured});
    const VehicleRun wrong = runVehicle(r, {SensorStates::kBiases, constraints(false, true)});
    INFO("seed " << seed << std::setprecision(4) << ": outage horizontal RMSE, IMU rotated: without NHC "
                 << plain.outage_hrmse << " m, NHC with the mounting " << right.outage_hrmse << " m, NHC assuming none "
                 << wrong.outage_hrmse << " m; IMU aligned with the car, NHC " << reference.outage_hrmse << " m");
    CHECK(right.outage_hrmse < 0.15 * plain.outage_hrmse);
    CHECK(right.outage_hrmse < 1.5 * reference.outage_hrmse);
    CHECK(right.outage_hrmse < 0.5 * wrong.outage_hrmse);
  }
}

TEST_CASE("vehicle constraints: ZUPT and NHC do not allocate on the hot path", "[fusion][vehicle][allocation]") {
  CarDriveOptions o{1};
  o.vibration = true;
  const CarDrive d = makeCarDrive(o);
  for (SensorStates states : {SensorStates::kNone, SensorStates::kBiasesAndScales}) {
    SingleImuConfig c = singleConfig(d.noise, "ukf");
    c.filter.sensors.states = states;
    c.filter.lever_arm = d.lever_arm;
    c.vehicle = constraints(true, true);
    c.vehicle->nhc_lever_arm = Eigen::Vector3d(0.0, -1.0, -0.3);
    SingleImuEngine engine(c);
    engine.initialize(d.truth.front().nav);
    std::size_t gi = 0;
    // 5-60 s: the static start (ZUPT), the start of the drive (NHC).
    for (std::size_t k = 0; k < 6000; ++k) {
      if (k == 500) alloc_counter::start();
      engine.addImu(d.imu[k]);
      while (gi < d.gnss.size() && d.gnss[gi].t < d.imu[k + 1].t) engine.addGnss(d.gnss[gi++]);
    }
    const long n = alloc_counter::stop();
    const VehicleConstraintCounts& counts = engine.vehicleConstraints()->counts();
    INFO(toString(states) << ": " << counts.zupt_updates << " ZUPT, " << counts.nhc_updates << " NHC updates");
    // ZUPT (0.1 s period) over most of the 30 s static start: 214 updates
    // built by GCC -O3, 200 by clang -O1, as the static detector's decisions
    // near its threshold follow the last bits of the data.
    CHECK(counts.zupt_updates > 150);
    CHECK(counts.nhc_updates > 50);
    CHECK(n == 0);
  }
}
