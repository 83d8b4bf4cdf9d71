// Cross-checks between filters that must agree on a nonlinear problem.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "imanav/base/gaussian.hpp"
#include "imanav/filters/benchmarks.hpp"
#include "imanav/filters/ckf.hpp"
#include "imanav/filters/ekf.hpp"
#include "imanav/filters/srukf.hpp"
#include "imanav/filters/ukf.hpp"
#include "test_models.hpp"

using imanav::GaussianRng;
using namespace imanav::filters;

namespace {

// Runs a and b side by side on seeded range-bearing data; returns the largest
// difference of state and covariance relative to max(1, |value|).
double divergence(Filter& a, Filter& b, std::uint64_t seed, int steps = 60) {
  const ConstantVelocity2D process;
  const RangeBearing meas;
  const StateMatrix Q = ConstantVelocity2D::processNoise(0.05, 1.0);
  MeasMatrix R = MeasMatrix::Zero(2, 2);
  R.diagonal() << 4.0, 1e-4;
  StateVector x(4);
  x << 120.0, 80.0, -1.5, 2.0;
  StateMatrix P = StateMatrix::Zero(4, 4);
  P.diagonal() << 100.0, 100.0, 1.0, 1.0;
  REQUIRE(a.reset(x, P).ok());
  REQUIRE(b.reset(x, P).ok());
  GaussianRng rng(seed);
  const MeasMatrix LR = R.llt().matrixL();
  StateVector truth = x + rng.sample(StateMatrix(P.llt().matrixL())), next;
  double worst = 0.0;
  auto rel = [](const auto& u, const auto& v) {
    return ((u - v).array().abs() / v.array().abs().max(1.0)).maxCoeff();
  };
  for (int k = 0; k < steps; ++k) {
    process.propagate(truth, 1.0, next);
    truth = next;
    MeasVector z;
    meas.predict(truth, z);
    z += rng.sample(LR);
    REQUIRE(a.predict(process, Q, 1.0).ok());
    REQUIRE(b.predict(process, Q, 1.0).ok());
    REQUIRE(a.update(meas, z, R).ok());
    REQUIRE(b.update(meas, z, R).ok());
    worst = std::max({worst, rel(a.state(), b.state()), rel(a.covariance(), b.covariance())});
  }
  return worst;
}

}  // namespace

TEST_CASE("SR-UKF equals the UKF on a nonlinear problem", "[srukf]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    Ukf ukf;
    SrUkf sr;
    CHECK(divergence(ukf, sr, seed) < 1e-9);
    const StateMatrix& S = sr.sqrtCovariance();
    CHECK(S.isLowerTriangular());
    CHECK(S.diagonal().minCoeff() > 0.0);
    CHECK(sr.fallbackCount() == 0);
  }
}

TEST_CASE("SR-UKF with a negative W0(c) (n = 15) matches the UKF", "[srukf]") {
  using filters_test::SmoothMeasurement;
  using filters_test::SmoothProcess;
  const int n = 15, m = 6;
  const SmoothProcess process(n, false);
  const SmoothMeasurement meas(m, n, false);
  const StateMatrix Q = 1e-3 * StateMatrix::Identity(n, n);
  const MeasMatrix R = 1e-2 * MeasMatrix::Identity(m, m);
  Ukf ukf;
  SrUkf sr;
  REQUIRE(ukf.reset(StateVector::LinSpaced(n, -1.0, 1.0), 0.3 * StateMatrix::Identity(n, n)).ok());
  REQUIRE(sr.reset(StateVector::LinSpaced(n, -1.0, 1.0), 0.3 * StateMatrix::Identity(n, n)).ok());
  REQUIRE(ukf.layout().wc(0) < 0.0);
  GaussianRng rng(5);
  for (int k = 0; k < 50; ++k) {
    MeasVector z = MeasVector::Zero(m);
    for (int i = 0; i < m; ++i) z(i) = 0.1 * rng();
    REQUIRE(ukf.predict(process, Q, 0.1).ok());
    REQUIRE(sr.predict(process, Q, 0.1).ok());
    REQUIRE(ukf.update(meas, z, R).ok());
    REQUIRE(sr.update(meas, z, R).ok());
  }
  CHECK((ukf.state() - sr.state()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((ukf.covariance() - sr.covariance()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((ukf.lastInnovationCovariance() - sr.lastInnovationCovariance()).cwiseAbs().maxCoeff() <
        1e-9);
}

TEST_CASE("CKF equals the UKF with alpha = 1, beta = 0, kappa = 0", "[ckf]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    UkfParams p;
    p.beta = 0.0;
    p.kappa = 0.0;  // lambda = 0: W0 = 0, gamma = sqrt(n)
    Ukf ukf(p);
    Ckf ckf;
    CHECK(divergence(ukf, ckf, seed) < 1e-9);
  }
}

TEST_CASE("EKF numeric Jacobians agree with the analytic ones", "[ekf]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    EkfParams p;
    p.numeric_jacobians = true;
    Ekf analytic, numeric(p);
    CHECK(divergence(analytic, numeric, seed) < 1e-6);
  }
}

TEST_CASE("EKF uses the analytic Jacobian when the model provides one", "[ekf]") {
  // A deliberately wrong analytic Jacobian must change the result.
  class WrongJacobian : public ConstantVelocity2D {
   public:
    bool jacobian(const StateVector&, double, StateMatrix& F) const override {
      F = StateMatrix::Identity(4, 4);
      return true;
    }
  };
  const StateMatrix Q = ConstantVelocity2D::processNoise(0.05, 1.0);
  Ekf ekf;
  REQUIRE(ekf.reset(StateVector::Zero(4), StateMatrix::Identity(4, 4)).ok());
  REQUIRE(ekf.predict(WrongJacobian(), Q, 1.0).ok());
  CHECK(ekf.covariance()(0, 0) == Approx(1.0 + Q(0, 0)));
  EkfParams p;
  p.numeric_jacobians = true;
  Ekf numeric(p);
  REQUIRE(numeric.reset(StateVector::Zero(4), StateMatrix::Identity(4, 4)).ok());
  REQUIRE(numeric.predict(WrongJacobian(), Q, 1.0).ok());
  CHECK(numeric.covariance()(0, 0) == Approx(2.0 + Q(0, 0)));
}

TEST_CASE("EKF parameters are validated", "[ekf]") {
  EkfParams p;
  p.numeric_step = 0.0;
  CHECK_THROWS_AS(Ekf(p), std::invalid_argument);
  p.numeric_step = NAN;
  CHECK_THROWS_AS(Ekf(p), std::invalid_argument);
  SrUkfParams s;
  s.alpha = -1.0;
  CHECK_THROWS_AS(SrUkf(s), std::invalid_argument);
  CkfParams c;
  c.checks.psd_tolerance = NAN;
  CHECK_THROWS_AS(Ckf(c), std::invalid_argument);
}
