// Status, models, closed-loop resets and commit-on-success semantics.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "imanav/base/gaussian.hpp"
#include "imanav/filters/benchmarks.hpp"
#include "test_filter_list.hpp"

using imanav::GaussianRng;
using namespace imanav::filters;

TEST_CASE("FilterStatus carries a code and a bounded message", "[interface]") {
  const FilterStatus ok = FilterStatus::success();
  CHECK(ok.ok());
  CHECK(std::strlen(ok.message()) == 0);
  const FilterStatus e = FilterStatus::error(StatusCode::InvalidTimeStep, "dt = %g", -1.0);
  CHECK_FALSE(e.ok());
  CHECK(e.code() == StatusCode::InvalidTimeStep);
  CHECK(std::string(e.message()) == "dt = -1");
  const std::string longer(500, 'x');
  const FilterStatus t = FilterStatus::error(StatusCode::NumericalFailure, "%s", longer.c_str());
  CHECK(std::strlen(t.message()) == FilterStatus::kMessageSize - 1);
  CHECK(std::string(toString(StatusCode::NotPositiveDefinite)) == "NotPositiveDefinite");
}

TEST_CASE("linear model adapters", "[interface]") {
  StateMatrix F(2, 2);
  F << 1.0, 0.5, 0.0, 1.0;
  const LinearProcessModel process(F);
  StateVector x(2), out;
  x << 1.0, 2.0;
  process.propagate(x, 0.1, out);
  CHECK(out == F * x);
  StateMatrix J;
  CHECK(process.jacobian(x, 0.1, J));
  CHECK(J == F);
  MeasJacobian H(1, 2);
  H << 0.0, 3.0;
  const LinearMeasurementModel meas(H);
  CHECK(meas.dim() == 1);
  CHECK(meas.stateDim() == 2);
  MeasVector z;
  meas.predict(x, z);
  CHECK(z(0) == 6.0);
}

TEST_CASE("angles wrap to (-pi, pi]", "[interface]") {
  constexpr double pi = std::numbers::pi;
  CHECK(wrapAngle(pi) == Approx(pi));
  CHECK(wrapAngle(-pi) == Approx(pi));
  CHECK(wrapAngle(3 * pi / 2) == Approx(-pi / 2));
  CHECK(wrapAngle(-7 * pi / 2) == Approx(pi / 2));
  CHECK(wrapAngle(0.25) == Approx(0.25));
}

TEST_CASE("seeded Gaussian samples are reproducible and standard", "[interface]") {
  GaussianRng a(7), b(7);
  double sum = 0.0, sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = a();
    REQUIRE(u == b());
    sum += u;
    sq += u * u;
  }
  CHECK(std::abs(sum / n) < 4.0 / std::sqrt(n));
  CHECK(std::abs(sq / n - 1.0) < 4.0 * std::sqrt(2.0 / n));
}

TEST_CASE("closed-loop reset: setState zeroes the error state and keeps P", "[interface]") {
  const ConstantVelocity2D process;
  const StateMatrix Q = ConstantVelocity2D::processNoise(0.1, 1.0);
  MeasJacobian H = MeasJacobian::Identity(2, 4);
  const LinearMeasurementModel meas(H);
  const MeasMatrix R = MeasMatrix::Identity(2, 2);
  for (const auto& nf : filters_test::allFilters()) {
    INFO(nf.name);
    auto f = nf.make();
    CHECK(f->stateDim() == 0);
    CHECK(f->predict(process, Q, 1.0).code() == StatusCode::DimensionMismatch);
    REQUIRE(f->reset(StateVector::Zero(4), StateMatrix::Identity(4, 4)).ok());
    CHECK(f->stateDim() == 4);
    REQUIRE(f->predict(process, Q, 1.0).ok());
    REQUIRE(f->update(meas, MeasVector::Constant(2, 0.7), R).ok());
    CHECK(f->lastInnovation().size() == 2);
    CHECK(f->lastInnovationCovariance().rows() == 2);
    const StateMatrix P = f->covariance();
    CHECK(f->state().norm() > 0.1);
    REQUIRE(f->setState(StateVector::Zero(4)).ok());
    CHECK(f->state() == StateVector::Zero(4));
    CHECK((f->covariance() - P).cwiseAbs().maxCoeff() < 1e-12);
    const StateMatrix P2 = 2.0 * StateMatrix::Identity(4, 4);
    REQUIRE(f->setState(StateVector::Ones(4), P2).ok());
    CHECK(f->state() == StateVector::Ones(4));
    CHECK((f->covariance() - P2).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("innovation and its covariance are those of the last update", "[interface]") {
  const LinearMeasurementModel meas(MeasJacobian::Identity(2, 4));
  MeasMatrix R(2, 2);
  R << 0.5, 0.1, 0.1, 0.4;
  MeasVector z(2);
  z << 1.0, -2.0;
  StateMatrix P0 = StateMatrix::Identity(4, 4);
  P0(0, 0) = 3.0;
  for (const auto& nf : filters_test::allFilters()) {
    INFO(nf.name);
    auto f = nf.make();
    REQUIRE(f->reset(StateVector::Zero(4), P0).ok());
    REQUIRE(f->update(meas, z, R).ok());
    CHECK((f->lastInnovation() - z).cwiseAbs().maxCoeff() < 1e-12);
    MeasMatrix S = P0.topLeftCorner(2, 2) + R;
    CHECK((f->lastInnovationCovariance() - S).cwiseAbs().maxCoeff() < 1e-12);
  }
}
