// The conformance checks must be able to fail: a small Kalman filter with one
// deliberate fault at a time fails the check aimed at that fault, while the
// same filter without a fault passes everything.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "imanav/filters/conformance.hpp"
#include "imanav/filters/detail/input_checks.hpp"

using namespace imanav::filters;

namespace {

enum class Fault {
  None,
  SkipCovarianceUpdate,  // P not reduced by the update
  OvershootUpdate,       // P - 2 K S K^T
  IgnoreProcessNoise,    // P = F P F^T (overconfident)
  NoInputValidation,     // accepts anything
  Nondeterministic,      // perturbed by a process-wide counter
};

// EKF with analytic Jacobians only, simple form P = (I - K H) P.
class TestKf : public Filter {
 public:
  explicit TestKf(Fault fault) : fault_(fault) {}
  std::string_view name() const override { return "test-kf"; }

  FilterStatus reset(const StateVector& x0, const StateMatrix& P0) override {
    if (fault_ != Fault::NoInputValidation) {
      FilterStatus s = checks_.stateAndCovariance(x0, P0);
      if (!s.ok()) return s;
    }
    x_ = x0;
    P_ = P0;
    return FilterStatus::success();
  }

  FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) override {
    if (fault_ != Fault::NoInputValidation) {
      FilterStatus s = checks_.process(model, Q, dt, static_cast<int>(x_.size()));
      if (!s.ok()) return s;
    }
    StateMatrix F;
    if (!model.jacobian(x_, dt, F))
      return FilterStatus::error(StatusCode::NumericalFailure, "no Jacobian");
    StateVector x;
    model.propagate(x_, dt, x);
    if (fault_ != Fault::NoInputValidation && !x.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure, "NaN");
    x_ = x;
    P_ = F * P_ * F.transpose();
    if (fault_ != Fault::IgnoreProcessNoise) P_ += Q;
    if (fault_ == Fault::Nondeterministic) x_(0) += 1e-9 * static_cast<double>(++counter_ % 7);
    return FilterStatus::success();
  }

  FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                      const MeasMatrix& R) override {
    if (fault_ != Fault::NoInputValidation) {
      FilterStatus s = checks_.measurement(model, z, R, static_cast<int>(x_.size()));
      if (!s.ok()) return s;
    }
    MeasJacobian H;
    MeasVector zhat;
    if (!model.jacobian(x_, H))
      return FilterStatus::error(StatusCode::NumericalFailure, "no Jacobian");
    model.predict(x_, zhat);
    if (fault_ != Fault::NoInputValidation && !zhat.allFinite())
      return FilterStatus::error(StatusCode::NumericalFailure, "NaN");
    S_ = H * P_ * H.transpose() + R;
    const GainMatrix K = P_ * H.transpose() * S_.llt().solve(MeasMatrix::Identity(z.size(), z.size()));
    model.residual(z, zhat, nu_);
    x_ += K * nu_;
    if (fault_ == Fault::OvershootUpdate) P_ -= 2.0 * K * S_ * K.transpose();
    else if (fault_ != Fault::SkipCovarianceUpdate)
      P_ = (StateMatrix::Identity(x_.size(), x_.size()) - K * H) * P_;
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    return FilterStatus::success();
  }

  const StateVector& state() const override { return x_; }
  StateMatrix covariance() const override { return P_; }
  const MeasVector& lastInnovation() const override { return nu_; }
  const MeasMatrix& lastInnovationCovariance() const override { return S_; }
  FilterStatus setState(const StateVector& x) override {
    if (fault_ != Fault::NoInputValidation) {
      FilterStatus s = checks_.state(x, static_cast<int>(x_.size()));
      if (!s.ok()) return s;
    }
    x_ = x;
    return FilterStatus::success();
  }
  FilterStatus setState(const StateVector& x, const StateMatrix& P) override {
    if (fault_ != Fault::NoInputValidation) {
      FilterStatus s = checks_.state(x, static_cast<int>(x_.size()));
      if (!s.ok()) return s;
      s = checks_.stateAndCovariance(x, P);
      if (!s.ok()) return s;
    }
    x_ = x;
    P_ = P;
    return FilterStatus::success();
  }

 private:
  static inline long counter_ = 0;
  Fault fault_;
  detail::InputChecks checks_;
  StateVector x_;
  StateMatrix P_;
  MeasVector nu_;
  MeasMatrix S_;
};

FilterFactory with(Fault fault) {
  return [fault] { return std::make_unique<TestKf>(fault); };
}

// Both Monte-Carlo checks on three seeds; returns how many seeds passed each.
std::pair<int, int> consistencyPasses(Fault fault) {
  int nees = 0, nis = 0;
  for (std::uint64_t seed : {101, 102, 103}) {
    ConsistencyOptions o;
    o.seed = seed;
    const auto r = checkConsistency(with(fault), o);
    nees += r[0].pass;
    nis += r[1].pass;
  }
  return {nees, nis};
}

}  // namespace

TEST_CASE("the fault-free test filter passes every check", "[conformance][broken]") {
  for (const CheckResult& r : runConformance(with(Fault::None))) {
    INFO(r.name << ": " << r.measured << " / " << r.threshold << " " << r.detail);
    CHECK(r.pass);
  }
}

TEST_CASE("skipping the covariance update fails the KF match and consistency",
          "[conformance][broken]") {
  CHECK_FALSE(checkLinearGaussian(with(Fault::SkipCovarianceUpdate)).pass);
  const auto [nees, nis] = consistencyPasses(Fault::SkipCovarianceUpdate);
  CHECK(nees == 0);
  CHECK(nis == 0);
}

TEST_CASE("an overshooting covariance update fails the SPD stress", "[conformance][broken]") {
  const CheckResult r = checkCovarianceStability(with(Fault::OvershootUpdate));
  INFO(r.detail);
  CHECK_FALSE(r.pass);
  CHECK(r.measured > 0.0);
  CHECK_FALSE(checkLinearGaussian(with(Fault::OvershootUpdate)).pass);
}

TEST_CASE("ignoring process noise fails NEES and NIS", "[conformance][broken]") {
  const auto [nees, nis] = consistencyPasses(Fault::IgnoreProcessNoise);
  CHECK(nees == 0);
  CHECK(nis == 0);
}

TEST_CASE("missing input validation fails the bad-input check", "[conformance][broken]") {
  const CheckResult r = checkBadInputs(with(Fault::NoInputValidation));
  INFO(r.detail);
  CHECK_FALSE(r.pass);
  CHECK(r.measured >= 10.0);
}

TEST_CASE("a nondeterministic filter fails the determinism check", "[conformance][broken]") {
  const CheckResult r = checkDeterminism(with(Fault::Nondeterministic));
  INFO(r.detail);
  CHECK_FALSE(r.pass);
}

TEST_CASE("a factory that returns nothing fails every check", "[conformance][broken]") {
  const FilterFactory none = [] { return std::unique_ptr<Filter>(); };
  for (const CheckResult& r : runConformance(none)) {
    INFO(r.name << ": " << r.detail);
    CHECK_FALSE(r.pass);
  }
}
