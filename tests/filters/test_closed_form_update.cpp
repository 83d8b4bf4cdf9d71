// The sigma-point filters evaluate eqs. (14)-(17) in closed form for a
// measurement model that declares itself z = d .* x (the local filters' eq.
// 7). These tests hold that path to the sigma-point sums it replaces, for
// the UKF's weight options and the CKF, on fixed-size and general steps, and
// check that it is taken only when enabled and that it rejects what the sums
// reject.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "imanav/filters/ckf.hpp"
#include "imanav/filters/ukf.hpp"
#include "test_models.hpp"

using namespace imanav::filters;

namespace {

// DiagonalMeasurementModel that counts the sigma-point evaluations.
class CountingDiagonal : public DiagonalMeasurementModel {
 public:
  using DiagonalMeasurementModel::DiagonalMeasurementModel;
  void predictPoints(const SigmaMatrix& X, MeasSigmaMatrix& Z) const override {
    ++point_calls;
    DiagonalMeasurementModel::predictPoints(X, Z);
  }
  mutable int point_calls = 0;
};

struct Variant {
  const char* name;
  bool ckf;
  UkfParams ukf;
};

std::vector<Variant> variants() {
  std::vector<Variant> out;
  out.push_back({"ukf default", false, {}});
  UkfParams mean;
  mean.innovation_weights = InnovationWeights::Mean;
  out.push_back({"ukf W(m) in eq. 16", false, mean});
  UkfParams small;
  small.alpha = 0.3;
  small.kappa = 0.0;
  out.push_back({"ukf alpha 0.3 kappa 0 (negative W0)", false, small});
  out.push_back({"ckf", true, {}});
  return out;
}

std::unique_ptr<SigmaPointFilter> make(const Variant& v, bool closed_form) {
  if (v.ckf) {
    CkfParams c;
    c.closed_form_linear_update = closed_form;
    return std::make_unique<Ckf>(c);
  }
  UkfParams u = v.ukf;
  u.closed_form_linear_update = closed_form;
  return std::make_unique<Ukf>(u);
}

// A random covariance with the spread of the local filters' states
// (attitude, velocity, latitude/longitude in rad, height) and correlations.
StateMatrix randomCovariance(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  StateMatrix A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  StateMatrix P = A * A.transpose() + StateMatrix::Identity(n, n) * 0.5;
  StateVector scale(n);
  for (int i = 0; i < n; ++i) scale(i) = i >= 6 && i < 8 ? 1e-6 : (i < 3 ? 1e-2 : 0.3);
  return scale.asDiagonal() * P * scale.asDiagonal();
}

MeasVector diagonalFor(int n) {
  MeasVector d = MeasVector::Ones(n);
  if (n == 9) {
    d(6) = 6.38e6;  // R_M + h
    d(7) = 5.45e6;  // (R_N + h) cos L
  } else {
    d(3) = 6.38e6;
    d(4) = 5.45e6;
  }
  return d;
}

}  // namespace

TEST_CASE("closed-form update for z = d .* x equals the sigma-point sums", "[filters][closed-form]") {
  std::mt19937_64 rng(20261215);
  std::normal_distribution<double> g;
  for (const Variant& v : variants()) {
    for (const int n : {9, 6}) {
      for (const bool fixed_size : {true, false}) {
        INFO(v.name << " n " << n << (fixed_size ? " fixed-size" : " general"));
        auto closed = make(v, true);
        auto sums = make(v, false);
        closed->setFixedSizeSteps(fixed_size);
        sums->setFixedSizeSteps(fixed_size);
        const filters_test::SmoothProcess process(n, false);
        const MeasVector d = diagonalFor(n);
        const CountingDiagonal closed_model(d), sums_model(d);
        double worst_x = 0.0, worst_p = 0.0, worst_nis = 0.0;
        for (int trial = 0; trial < 20; ++trial) {
          const StateMatrix P0 = randomCovariance(n, rng);
          StateVector x0(n);
          for (int i = 0; i < n; ++i) x0(i) = std::sqrt(P0(i, i)) * g(rng);
          REQUIRE(closed->reset(x0, P0).ok());
          REQUIRE(sums->reset(x0, P0).ok());
          const StateMatrix Q = randomCovariance(n, rng) * 1e-3;
          REQUIRE(closed->predict(process, Q, 0.01).ok());
          REQUIRE(sums->predict(process, Q, 0.01).ok());
          // Measurement noise at half the predicted spread: the update
          // shrinks every variance about five-fold (no extreme cancellation
          // in P - K Pxz^T, which would magnify rounding in either form).
          const StateMatrix P_pred = closed->covariance();
          MeasMatrix R = MeasMatrix::Zero(n, n);
          MeasVector z(n);
          for (int i = 0; i < n; ++i) {
            const double sigma = 0.5 * std::sqrt(P_pred(i, i)) * d(i);
            R(i, i) = sigma * sigma;
            z(i) = d(i) * closed->state()(i) + 3.0 * sigma * g(rng);
          }
          REQUIRE(closed->update(closed_model, z, R).ok());
          REQUIRE(sums->update(sums_model, z, R).ok());
          const StateMatrix& Pc = closed->covariance();
          const StateMatrix& Ps = sums->covariance();
          for (int i = 0; i < n; ++i) {
            const double sd = std::sqrt(Ps(i, i));
            worst_x = std::max(worst_x, std::abs(closed->state()(i) - sums->state()(i)) / sd);
            for (int j = 0; j < n; ++j)
              worst_p = std::max(worst_p, std::abs(Pc(i, j) - Ps(i, j)) / (sd * std::sqrt(Ps(j, j))));
          }
          worst_nis = std::max(worst_nis, std::abs(closed->lastNis() - sums->lastNis()) / sums->lastNis());
        }
        // Different sums of the same exact quantities: rounding only, in
        // units of the standard deviations (measured below 1e-13).
        CHECK(worst_x < 1e-12);
        CHECK(worst_p < 1e-12);
        CHECK(worst_nis < 1e-12);
        CHECK(closed_model.point_calls == 0);
        CHECK(sums_model.point_calls == 20);
      }
    }
  }
}

TEST_CASE("closed-form update rejects a bad diagonal and keeps the state", "[filters][closed-form]") {
  for (const Variant& v : variants()) {
    INFO(v.name);
    const int n = 9;
    auto f = make(v, true);
    StateMatrix P0 = StateMatrix::Identity(n, n) * 0.1;
    REQUIRE(f->reset(StateVector::Constant(n, 0.1), P0).ok());
    const StateVector x_before = f->state();
    const StateMatrix P_before = f->covariance();
    MeasVector d = MeasVector::Ones(n);
    d(4) = std::numeric_limits<double>::quiet_NaN();
    const DiagonalMeasurementModel model(d);
    const FilterStatus s = f->update(model, MeasVector::Zero(n), MeasMatrix::Identity(n, n));
    CHECK(s.code() == StatusCode::NumericalFailure);
    CHECK(f->state() == x_before);
    CHECK(f->covariance() == P_before);

    // A zero diagonal measures nothing: S = R, a zero gain, the state kept.
    const DiagonalMeasurementModel zero(MeasVector::Zero(n));
    REQUIRE(f->update(zero, MeasVector::Zero(n), MeasMatrix::Identity(n, n)).ok());
    CHECK(f->state() == x_before);
    CHECK(f->covariance() == P_before);
  }
}
