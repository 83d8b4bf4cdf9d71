// The sigma-point filters run their steps on fixed-size Eigen types for the
// navigation shapes (n = 6, 9, 15, 21 with m = 3, 6, 9) and on fixed-maximum-size
// types otherwise. Both are one template; these tests hold the fixed-size
// instantiations to the general one, and the cached Cholesky factor of P to
// a freshly computed one.
#include <catch2/catch.hpp>
#include <memory>

#include "imanav/filters/ckf.hpp"
#include "imanav/filters/ukf.hpp"
#include "test_models.hpp"

using namespace imanav::filters;

namespace {

std::unique_ptr<SigmaPointFilter> makeFilter(const std::string& kind) {
  if (kind == "ukf") return std::make_unique<Ukf>();
  return std::make_unique<Ckf>();
}

StateMatrix initialCovariance(int n) {
  StateMatrix P = StateMatrix::Identity(n, n) * 0.2;
  for (int i = 0; i + 1 < n; ++i) P(i, i + 1) = P(i + 1, i) = 0.05;
  return P;
}

double relativeDifference(const StateMatrix& a, const StateMatrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("fixed-size sigma-point steps agree with the general ones", "[filters][fixed-size]") {
  const std::pair<int, int> shapes[] = {{9, 9}, {9, 6}, {9, 3}, {6, 6}, {6, 3}, {9, 2}, {6, 4}, {15, 6}, {15, 3}, {21, 6}, {21, 3}, {21, 2}};
  for (const std::string kind : {"ukf", "ckf"}) {
    for (const auto& [n, m] : shapes) {
      INFO(kind << " n " << n << " m " << m);
      auto fixed = makeFilter(kind);
      auto general = makeFilter(kind);
      general->setFixedSizeSteps(false);
      StateVector x0 = StateVector::LinSpaced(n, 0.1, 0.9);
      REQUIRE(fixed->reset(x0, initialCovariance(n)).ok());
      REQUIRE(general->reset(x0, initialCovariance(n)).ok());
      const filters_test::SmoothProcess process(n, false);
      const filters_test::SmoothMeasurement measurement(m, n, false);
      const StateMatrix Q = StateMatrix::Identity(n, n) * 1e-3;
      const MeasMatrix R = MeasMatrix::Identity(m, m) * 1e-2;
      double worst_x = 0.0, worst_p = 0.0, worst_nis = 0.0;
      for (int k = 0; k < 50; ++k) {
        REQUIRE(fixed->predict(process, Q, 0.1).ok());
        REQUIRE(general->predict(process, Q, 0.1).ok());
        MeasVector z = MeasVector::Constant(m, 0.3 + 0.01 * k);
        REQUIRE(fixed->update(measurement, z, R).ok());
        REQUIRE(general->update(measurement, z, R).ok());
        worst_x = std::max(worst_x, (fixed->state() - general->state()).cwiseAbs().maxCoeff());
        worst_p = std::max(worst_p, relativeDifference(fixed->covariance(), general->covariance()));
        worst_nis = std::max(worst_nis, std::abs(fixed->lastNis() - general->lastNis()) / general->lastNis());
      }
      // Same sums, evaluated in a different order by Eigen's fixed-size and
      // dynamic-size kernels: rounding-level differences only.
      CHECK(worst_x < 1e-13);
      CHECK(worst_p < 1e-12);
      CHECK(worst_nis < 1e-12);
      // The filter's NIS from its kept factor of S equals the interface's
      // default (factorising S afresh).
      const double nis = fixed->lastNis();
      CHECK(std::abs(nis - fixed->Filter::lastNis()) <= 1e-12 * nis);
    }
  }
}

TEST_CASE("a replaced covariance is factorised afresh, not taken from the last commit", "[filters][fixed-size]") {
  const int n = 9, m = 9;
  const filters_test::SmoothProcess process(n, false);
  const filters_test::SmoothMeasurement measurement(m, n, false);
  const StateMatrix Q = StateMatrix::Identity(n, n) * 1e-3;
  const MeasMatrix R = MeasMatrix::Identity(m, m) * 1e-2;
  const StateVector x0 = StateVector::Constant(n, 0.2);

  Ukf used;
  REQUIRE(used.reset(x0, initialCovariance(n)).ok());
  for (int k = 0; k < 5; ++k) {
    REQUIRE(used.predict(process, Q, 0.1).ok());
    REQUIRE(used.update(measurement, MeasVector::Constant(m, 0.4), R).ok());
  }
  const StateMatrix P1 = initialCovariance(n) * 3.0;
  REQUIRE(used.setState(x0, P1).ok());
  Ukf fresh;
  REQUIRE(fresh.reset(x0, P1).ok());
  REQUIRE(used.predict(process, Q, 0.1).ok());
  REQUIRE(fresh.predict(process, Q, 0.1).ok());
  CHECK(used.state() == fresh.state());
  CHECK(used.covariance() == fresh.covariance());

  // A refused covariance leaves the filter, and its next step, untouched.
  Ukf twin;
  REQUIRE(twin.reset(x0, P1).ok());
  REQUIRE(twin.predict(process, Q, 0.1).ok());
  StateMatrix bad = P1;
  bad(0, 0) = -1.0;
  CHECK_FALSE(used.setState(used.state(), bad).ok());
  REQUIRE(used.update(measurement, MeasVector::Constant(m, 0.4), R).ok());
  REQUIRE(twin.update(measurement, MeasVector::Constant(m, 0.4), R).ok());
  CHECK(used.state() == twin.state());
  CHECK(used.covariance() == twin.covariance());
}
