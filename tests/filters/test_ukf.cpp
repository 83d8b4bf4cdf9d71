// UKF weights (paper, below eq. 12), eq.-(16) option and the PSD fallback.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>

#include "imanav/filters/benchmarks.hpp"
#include "imanav/filters/ukf.hpp"

using namespace imanav::filters;
using Catch::Matchers::WithinAbs;

TEST_CASE("UKF weights sum to one; the paper's printed W0(m) does not", "[ukf]") {
  for (double alpha : {1e-3, 0.5, 1.0}) {
    for (int n = 1; n <= kMaxState; ++n) {
      UkfParams p;
      p.alpha = alpha;
      SigmaLayout l;
      REQUIRE(Ukf::layoutFor(p, n, l));
      INFO("alpha " << alpha << " n " << n);
      const double lambda = alpha * alpha * 3.0 - n;  // kappa = 3 - n
      CHECK_THAT(l.gamma, WithinAbs(std::sqrt(3.0) * alpha, 1e-12));
      // Rounding of the sum scales with sum |W| (about 1e7 for alpha = 1e-3).
      CHECK_THAT(l.wm.sum(), WithinAbs(1.0, 1e-15 * l.wm.cwiseAbs().sum()));
      CHECK_THAT(l.wm(0), WithinAbs(lambda / (n + lambda), 1e-6 * std::abs(l.wm(0))));
      CHECK_THAT(l.wc(0) - l.wm(0), WithinAbs(1.0 - alpha * alpha + 2.0, 1e-6));
      CHECK(l.wm.size() == 2 * n + 1);
      const double paper_w0m = 1.0 / (n + lambda);
      const double paper_sum = paper_w0m + 2 * n * l.wm(1);
      CHECK_THAT(paper_sum, WithinAbs((n + 1) / (n + lambda), 1e-9 * paper_sum));
      // The printed weight is right only in the special case lambda = 1.
      if (std::abs(lambda - 1.0) > 1e-9) CHECK(std::abs(paper_sum - 1.0) > 0.3);
    }
  }
}

TEST_CASE("UKF centre weights turn negative as the paper's kappa = 3 - n shrinks", "[ukf]") {
  SigmaLayout l;
  REQUIRE(Ukf::layoutFor(UkfParams{}, 4, l));
  CHECK_THAT(l.wm(0), WithinAbs(-1.0 / 3.0, 1e-15));
  CHECK_THAT(l.wc(0), WithinAbs(5.0 / 3.0, 1e-15));
  REQUIRE(Ukf::layoutFor(UkfParams{}, 15, l));
  CHECK_THAT(l.wm(0), WithinAbs(-4.0, 1e-14));
  CHECK_THAT(l.wc(0), WithinAbs(-2.0, 1e-14));
}

TEST_CASE("UKF parameters are validated", "[ukf]") {
  UkfParams p;
  p.alpha = 0.0;
  CHECK_THROWS_AS(Ukf(p), std::invalid_argument);
  p = UkfParams{};
  p.beta = NAN;
  CHECK_THROWS_AS(Ukf(p), std::invalid_argument);
  p = UkfParams{};
  p.kappa = INFINITY;
  CHECK_THROWS_AS(Ukf(p), std::invalid_argument);
  p = UkfParams{};
  p.checks.symmetry_tolerance = -1.0;
  CHECK_THROWS_AS(Ukf(p), std::invalid_argument);

  p = UkfParams{};
  p.kappa = -4.0;  // n + kappa = 0 for n = 4
  Ukf ukf(p);
  const FilterStatus s = ukf.reset(StateVector::Zero(4), StateMatrix::Identity(4, 4));
  CHECK(s.code() == StatusCode::NumericalFailure);
  CHECK(ukf.stateDim() == 0);
  CHECK(ukf.reset(StateVector::Zero(5), StateMatrix::Identity(5, 5)).ok());
}

namespace {
// Quadratic measurement z = x0^2 + x1 (makes Z_0 differ from the mean).
class Quadratic : public MeasurementModel {
 public:
  int dim() const override { return 1; }
  void predict(const StateVector& x, MeasVector& z) const override {
    z.resize(1);
    z(0) = x(0) * x(0) + x(1);
  }
};
}  // namespace

TEST_CASE("eq. (16) weights: W(m) and W(c) differ by (1 - alpha^2 + beta)(Z0 - zhat)^2",
          "[ukf]") {
  StateVector x0(2);
  x0 << 1.0, 0.5;
  StateMatrix P0(2, 2);
  P0 << 0.3, 0.05, 0.05, 0.2;
  MeasVector z(1);
  z << 1.7;
  MeasMatrix R = MeasMatrix::Constant(1, 1, 0.1);

  UkfParams pc;
  UkfParams pm;
  pm.innovation_weights = InnovationWeights::Mean;
  Ukf cov(pc), mean(pm);
  REQUIRE(cov.reset(x0, P0).ok());
  REQUIRE(mean.reset(x0, P0).ok());
  REQUIRE(cov.update(Quadratic(), z, R).ok());
  REQUIRE(mean.update(Quadratic(), z, R).ok());

  // Z0 - zhat = -sum_j W_j (Z_j - Z_0) = -(gamma^2 / (n + lambda)) P00 = -P00 with n = 2.
  const double d = -P0(0, 0);
  const double expected = (1.0 - 1.0 + 2.0) * d * d;
  CHECK_THAT(cov.lastInnovationCovariance()(0, 0) - mean.lastInnovationCovariance()(0, 0),
             WithinAbs(expected, 1e-12));
  CHECK_THAT(cov.lastInnovation()(0), WithinAbs(mean.lastInnovation()(0), 1e-15));
}

namespace {
// Component 0 becomes |x|^2, the others are kept: with W0(c) < 0 eq. (12)
// gives a negative variance for component 0.
class SquaredNorm : public ProcessModel {
 public:
  explicit SquaredNorm(int n) : n_(n) {}
  int dim() const override { return n_; }
  void propagate(const StateVector& x, double, StateVector& out) const override {
    out = x;
    out(0) = x.squaredNorm();
  }

 private:
  int n_;
};
}  // namespace

TEST_CASE("negative W0(c): indefinite eq.-(12) covariance falls back to W0(c) = 0", "[ukf]") {
  const int n = 15;
  UkfParams p;
  p.beta = 0.0;  // W0(c) = (3 - n) / 3 = -4
  const StateVector x0 = StateVector::Zero(n);
  const StateMatrix P0 = StateMatrix::Identity(n, n);
  const StateMatrix Q = 1e-6 * StateMatrix::Identity(n, n);

  Ukf ukf(p);
  REQUIRE(ukf.reset(x0, P0).ok());
  REQUIRE(ukf.predict(SquaredNorm(n), Q, 1.0).ok());
  CHECK(ukf.fallbackCount() == 1);
  // W0(c) = 0: var = 2n W_j (gamma^2 - n)^2 = 2n / (2 * 3) * (3 - 15)^2.
  CHECK_THAT(ukf.covariance()(0, 0), WithinAbs(n / 3.0 * 144.0 + 1e-6, 1e-9));
  CHECK(ukf.covariance().llt().info() == Eigen::Success);

  p.psd_fallback = false;
  Ukf strict(p);
  REQUIRE(strict.reset(x0, P0).ok());
  const FilterStatus s = strict.predict(SquaredNorm(n), Q, 1.0);
  CHECK(s.code() == StatusCode::NumericalFailure);
  CHECK(strict.state() == x0);
  CHECK(strict.covariance() == P0);
}

TEST_CASE("UKF update wraps the bearing residual across +-pi", "[ukf]") {
  StateVector x0(4);
  x0 << -100.0, 0.5, 0.0, 0.0;  // bearing close to +pi
  StateMatrix P0 = StateMatrix::Identity(4, 4);
  MeasVector z(2);
  z << 100.0, -std::numbers::pi + 0.002;  // just across the cut
  MeasMatrix R = MeasMatrix::Zero(2, 2);
  R.diagonal() << 1.0, 1e-4;
  Ukf ukf;
  REQUIRE(ukf.reset(x0, P0).ok());
  REQUIRE(ukf.update(RangeBearing(), z, R).ok());
  CHECK(std::abs(ukf.lastInnovation()(1)) < 0.01);
  CHECK(std::abs(ukf.state()(1) - x0(1)) < 1.0);
}

TEST_CASE("eq. (13): the update redraws sigma points from the predicted mean and covariance",
          "[ukf]") {
  // The propagated points do not carry Q, so they are not the sigma points of
  // the predicted (x, P); an update that redraws depends on (x, P) only.
  const ConstantVelocity2D process;
  const StateMatrix Q = ConstantVelocity2D::processNoise(0.1, 1.0);
  StateVector x0(4);
  x0 << 50.0, 30.0, 1.0, -0.5;
  const StateMatrix P0 = 9.0 * StateMatrix::Identity(4, 4);
  MeasVector z(2);
  z << 58.0, 0.52;
  MeasMatrix R = MeasMatrix::Zero(2, 2);
  R.diagonal() << 1.0, 1e-3;

  Ukf a;
  REQUIRE(a.reset(x0, P0).ok());
  REQUIRE(a.update(RangeBearing(), z, R).ok());  // nonlinear first, so P is not diagonal
  REQUIRE(a.predict(process, Q, 1.0).ok());
  Ukf b;
  REQUIRE(b.reset(a.state(), a.covariance()).ok());
  REQUIRE(a.update(RangeBearing(), z, R).ok());
  REQUIRE(b.update(RangeBearing(), z, R).ok());
  CHECK((a.state() - b.state()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((a.covariance() - b.covariance()).cwiseAbs().maxCoeff() < 1e-12);
}
