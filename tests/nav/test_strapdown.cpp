#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/strapdown.hpp"

using namespace imanav;
using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr Timestamp kDt = 10'000'000;  // 100 Hz

NavState staticState() {
  NavState s;
  s.llh = Vector3d(31.0 * kDeg, 121.5 * kDeg, 50.0);
  s.q_nb = quatFromEuler({40 * kDeg, 3 * kDeg, -2 * kDeg});
  return s;
}

// Error-free output of an IMU at rest on the earth.
ImuMeasurement staticSample(const NavState& s, Timestamp t) {
  const Eigen::Matrix3d c_nb = s.q_nb.toRotationMatrix().transpose();
  ImuMeasurement m;
  m.t = t;
  m.accel = c_nb * Vector3d(0, 0, normalGravity(s.llh.x(), s.llh.z()));
  m.gyro = c_nb * earthRateEnu(s.llh.x());
  return m;
}

}  // namespace

TEST_CASE("strapdown: an error-free static IMU stays put for 600 s", "[strapdown]") {
  const NavState s0 = staticState();
  Strapdown sd;
  sd.initialize(s0);
  REQUIRE(sd.update(staticSample(s0, 0)) == StrapdownStatus::kPrimed);
  for (int k = 1; k <= 60000; ++k) REQUIRE(sd.update(staticSample(s0, k * kDt)) == StrapdownStatus::kUpdated);
  const NavState& s = sd.state();
  CHECK(s.t == 600 * kNanosPerSecond);
  const Vector3d dpos = llhDeltaToEnu(s0.llh, s.llh - s0.llh);
  // Only rounding remains: 1e-6 m / 1e-7 m/s / 1e-10 rad after 60000 steps.
  CHECK(dpos.norm() < 1e-6);
  CHECK(s.vel_enu.norm() < 1e-7);
  CHECK(attitudeError(s.q_nb, s0.q_nb).norm() < 1e-10);
  INFO("static drift " << dpos.transpose() << " m");
  WARN("static 600 s drift: " << dpos.norm() << " m, velocity " << s.vel_enu.norm() << " m/s, attitude "
                              << attitudeError(s.q_nb, s0.q_nb).norm() << " rad");
}

TEST_CASE("strapdown: gravity is not compensated when the accelerometer reads zero", "[strapdown]") {
  // Free fall check of the sign of gravity: zero specific force -> falls down.
  NavState s0 = staticState();
  Strapdown sd;
  sd.initialize(s0);
  ImuMeasurement m = staticSample(s0, 0);
  m.accel.setZero();
  sd.update(m);
  for (int k = 1; k <= 100; ++k) {
    m.t = k * kDt;
    sd.update(m);
  }
  CHECK(sd.state().vel_enu.z() == Approx(-normalGravity(s0.llh.x(), s0.llh.z())).epsilon(1e-4));
  CHECK(sd.state().llh.z() - s0.llh.z() == Approx(-0.5 * 9.79).epsilon(1e-2));
}

TEST_CASE("strapdown: degenerate input leaves the state unchanged", "[strapdown]") {
  const NavState s0 = staticState();
  Strapdown sd;
  CHECK(sd.update(staticSample(s0, 0)) == StrapdownStatus::kNotInitialized);
  sd.initialize(s0);
  ImuMeasurement bad = staticSample(s0, 0);
  bad.gyro.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(sd.update(bad) == StrapdownStatus::kNonFinite);
  CHECK_FALSE(sd.primed());
  REQUIRE(sd.update(staticSample(s0, 0)) == StrapdownStatus::kPrimed);
  for (int k = 1; k <= 10; ++k) REQUIRE(sd.update(staticSample(s0, k * kDt)) == StrapdownStatus::kUpdated);
  const NavState before = sd.state();

  CHECK(sd.update(staticSample(s0, 10 * kDt)) == StrapdownStatus::kBadTime);  // dt = 0
  CHECK(sd.update(staticSample(s0, 5 * kDt)) == StrapdownStatus::kBadTime);   // dt < 0
  ImuMeasurement nan = staticSample(s0, 11 * kDt);
  nan.accel.z() = std::numeric_limits<double>::infinity();
  CHECK(sd.update(nan) == StrapdownStatus::kNonFinite);
  ImuMeasurement huge = staticSample(s0, 11 * kDt);
  huge.accel.x() = 1e308;  // finite input that overflows the propagation
  huge.gyro.y() = 1e308;
  CHECK(sd.update(huge) == StrapdownStatus::kNonFinite);

  const NavState& after = sd.state();
  CHECK(after.t == before.t);
  CHECK(after.llh == before.llh);
  CHECK(after.vel_enu == before.vel_enu);
  CHECK(after.q_nb.coeffs() == before.q_nb.coeffs());
  // The history is untouched too: the next good sample continues exactly.
  Strapdown ref;
  ref.initialize(s0);
  ref.update(staticSample(s0, 0));
  for (int k = 1; k <= 11; ++k) ref.update(staticSample(s0, k * kDt));
  REQUIRE(sd.update(staticSample(s0, 11 * kDt)) == StrapdownStatus::kUpdated);
  CHECK(sd.state().llh == ref.state().llh);
  CHECK(sd.state().vel_enu == ref.state().vel_enu);
}

TEST_CASE("strapdown: applyCorrection removes an error of the eq. (2) convention", "[strapdown]") {
  NavState truth = staticState();
  truth.vel_enu = Vector3d(10, -3, 1);
  const Vector3d phi(2e-3, -1e-3, 4e-3), dv(0.1, 0.2, -0.3), dpos(1e-6, -2e-6, 5.0);
  NavState est = truth;
  est.q_nb = quatFromRotationVector(-phi) * truth.q_nb;
  est.vel_enu += dv;
  est.llh += dpos;
  Strapdown sd;
  sd.initialize(est);
  sd.applyCorrection(phi, dv, dpos);
  CHECK(attitudeError(sd.state().q_nb, truth.q_nb).norm() < 1e-15);
  CHECK((sd.state().vel_enu - truth.vel_enu).norm() < 1e-14);
  CHECK((sd.state().llh - truth.llh).norm() < 1e-12);
}
