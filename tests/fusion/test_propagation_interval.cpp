// GnssInsFilter's covariance propagation interval (propagation_interval):
// the IMU steps of an interval are joined into one step of eq. (6); an
// update first completes the interval; a reset discards it.
#include <catch2/catch.hpp>

#include <cmath>

#include "car_drive.hpp"
#include "engines.hpp"
#include "imanav/fusion/process_noise.hpp"

using namespace imanav;
using namespace imanav::fusion;
using namespace fusion_test;

namespace {

GnssInsConfig config(const CarDrive& d, double interval) {
  GnssInsConfig g;
  g.sensors.states = SensorStates::kBiasesAndScales;
  g.sensors.model = sensorStateModel(d.noise);
  g.noise = processNoiseWithSensorStates(d.noise, g.sensors.scale_noise, 1.0);
  g.propagation_interval = interval;
  return g;
}

// IMU step k (k >= 1) of the drive, about the true trajectory.
void step(GnssInsFilter& f, const CarDrive& d, std::size_t k) {
  const double dt = toSeconds(d.imu[k].t - d.imu[k - 1].t);
  f.predict(d.truth[k - 1].nav, d.truth[k].nav, d.imu[k], dt);
}

// A fix of the IMU's position and velocity (no lever arm in config()).
nav::GnssMeasurement fixAt(const CarDrive& d, std::size_t k) {
  nav::GnssMeasurement fix;
  fix.t = d.truth[k].nav.t;
  fix.llh = d.truth[k].nav.llh;
  fix.pos_std_enu = Eigen::Vector3d(0.02, 0.02, 0.04);
  fix.vel_enu = d.truth[k].nav.vel_enu;
  fix.vel_std_enu = Eigen::Vector3d::Constant(0.02);
  fix.has_velocity = true;
  fix.valid = true;
  return fix;
}

// Largest relative difference of the diagonals of two covariances.
double diagonalDifference(const filters::StateMatrix& a, const filters::StateMatrix& b) {
  return ((a.diagonal() - b.diagonal()).cwiseQuotient(b.diagonal())).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("propagation interval: joined steps give the step-by-step covariance", "[fusion][propagation_interval]") {
  const CarDrive d = makeCarDrive({3});
  // 40 s to 60 s of the drive: moving, accelerating and turning.
  const std::size_t first = 4000, last = 6000;
  GnssInsFilter every(config(d, 0.0), filterFactory("ukf")());
  GnssInsFilter joined(config(d, 0.05), filterFactory("ukf")());
  REQUIRE(every.reset(d.truth[first].nav.llh, carDriveStartSigma()).ok());
  REQUIRE(joined.reset(d.truth[first].nav.llh, carDriveStartSigma()).ok());
  filters::StateMatrix last_propagated = joined.covariance();
  double worst = 0.0;
  for (std::size_t k = first + 1; k <= last; ++k) {
    step(every, d, k);
    step(joined, d, k);
    if ((k - first) % 5 != 0) {
      // Inside an interval the covariance is the last propagation's.
      REQUIRE(joined.covariance() == last_propagated);
      continue;
    }
    REQUIRE(joined.covariance() != last_propagated);
    last_propagated = joined.covariance();
    worst = std::max(worst, diagonalDifference(joined.covariance(), every.covariance()));
    if ((k - first) % 100 == 0) {  // a fix every second keeps the covariance bounded
      REQUIRE(every.update(d.truth[k].nav, fixAt(d, k)).verdict == GnssVerdict::kAccepted);
      REQUIRE(joined.update(d.truth[k].nav, fixAt(d, k)).verdict == GnssVerdict::kAccepted);
      REQUIRE(every.clearError().ok());
      REQUIRE(joined.clearError().ok());
      last_propagated = joined.covariance();
    }
  }
  INFO("largest relative difference of a variance over 20 s: " << worst);
  CHECK(worst > 0.0);
  CHECK(worst < 1e-3);  // measured 7e-5
}

TEST_CASE("propagation interval: an update completes the interval first, a reset discards it",
          "[fusion][propagation_interval]") {
  const CarDrive d = makeCarDrive({3});
  const std::size_t first = 4000, k_fix = first + 37;  // 37 steps into an interval of 100
  auto started = [&] {
    GnssInsFilter f(config(d, 1.0), filterFactory("ukf")());
    REQUIRE(f.reset(d.truth[first].nav.llh, carDriveStartSigma()).ok());
    for (std::size_t k = first + 1; k <= k_fix; ++k) step(f, d, k);
    return f;
  };
  GnssInsFilter direct = started(), completed = started();
  const filters::StateMatrix p0 = direct.covariance();
  REQUIRE(completed.completePrediction().ok());
  CHECK(completed.covariance() != p0);
  CHECK(completed.covariance().diagonal().head<3>().sum() > p0.diagonal().head<3>().sum());
  CHECK(completed.completePrediction().ok());  // nothing left: no change
  const filters::StateMatrix p_completed = completed.covariance();
  CHECK(completed.covariance() == p_completed);

  const GnssDecision a = direct.update(d.truth[k_fix].nav, fixAt(d, k_fix));
  const GnssDecision b = completed.update(d.truth[k_fix].nav, fixAt(d, k_fix));
  REQUIRE(a.verdict == GnssVerdict::kAccepted);
  CHECK(a.nis == b.nis);
  CHECK(direct.covariance() == completed.covariance());
  CHECK(direct.filter().state() == completed.filter().state());

  // updateLinear too (the vehicle constraints' path).
  GnssInsFilter linear = started(), linear_completed = started();
  REQUIRE(linear_completed.completePrediction().ok());
  filters::MeasJacobian H = filters::MeasJacobian::Zero(1, linear.dim());
  H(0, 4) = 1.0;  // the north velocity error
  const filters::MeasVector z = filters::MeasVector::Constant(1, 0.01);
  const filters::MeasMatrix R = filters::MeasMatrix::Constant(1, 1, 1e-4);
  REQUIRE(linear.updateLinear(H, z, R).ok());
  REQUIRE(linear_completed.updateLinear(H, z, R).ok());
  CHECK(linear.covariance() == linear_completed.covariance());

  // A reset drops the steps not yet propagated.
  GnssInsFilter reset = started();
  REQUIRE(reset.reset(d.truth[first].nav.llh, carDriveStartSigma()).ok());
  REQUIRE(reset.completePrediction().ok());
  CHECK(reset.covariance() == p0);
}
