// Bad inputs must be refused with the right code and change nothing.
#include <limits>

#include "conformance_util.hpp"
#include "imanav/filters/benchmarks.hpp"

namespace imanav::filters {

using namespace conformance;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class NanProcess : public ProcessModel {
 public:
  int dim() const override { return 4; }
  void propagate(const StateVector& x, double, StateVector& out) const override {
    out = x;
    out(1) = kNaN;
  }
};

class NanMeasurement : public MeasurementModel {
 public:
  int dim() const override { return 2; }
  void predict(const StateVector& x, MeasVector& z) const override {
    z = x.head(2);
    z(0) = kNaN;
  }
};

// Declares 4 states but returns 3 (a model bug the filter must catch).
class ShortProcess : public ProcessModel {
 public:
  int dim() const override { return 4; }
  void propagate(const StateVector& x, double, StateVector& out) const override { out = x.head(3); }
};

// Declares 2 measurements but returns 1.
class ShortMeasurement : public MeasurementModel {
 public:
  int dim() const override { return 2; }
  void predict(const StateVector& x, MeasVector& z) const override { z = x.head(1); }
};

struct Fixture {
  ConstantVelocity2D process;
  StateMatrix Q = ConstantVelocity2D::processNoise(0.1, 0.5);
  LinearMeasurementModel meas{MeasJacobian::Identity(2, 4)};
  MeasVector z = MeasVector::Constant(2, 1.0);
  MeasMatrix R = MeasMatrix::Identity(2, 2);
  StateVector x0 = (StateVector(4) << 1.0, 2.0, 0.3, -0.2).finished();
  StateMatrix P0 = StateMatrix::Identity(4, 4);
};

// A fresh filter after a few good steps.
std::unique_ptr<Filter> warmed(const FilterFactory& make, const Fixture& fx) {
  auto f = build(make);
  if (!f->reset(fx.x0, fx.P0).ok()) throw std::runtime_error("reset failed");
  for (int k = 0; k < 3; ++k) {
    MeasVector z = fx.z * (1.0 + 0.5 * k);
    if (!f->predict(fx.process, fx.Q, 0.5).ok() || !f->update(fx.meas, z, fx.R).ok())
      throw std::runtime_error("good step failed");
  }
  return f;
}

}  // namespace

CheckResult checkBadInputs(const FilterFactory& make) {
  static constexpr const char* kName = "bad_inputs_rejected";
  return guarded(kName, [&] {
    const Fixture fx;
    int cases = 0, failed = 0;
    std::string detail;

    // op(filter) performs one bad call; expect its code and no change.
    auto expect = [&](const char* what, StatusCode code, auto&& op) {
      ++cases;
      auto f = warmed(make, fx);
      const StateVector x = f->state();
      const StateMatrix P = f->covariance();
      const FilterStatus s = op(*f);
      const bool same = bitEqual(x, f->state()) && bitEqual(P, f->covariance());
      if (s.code() == code && same) return;
      ++failed;
      detail += format("%s: got %s%s; ", what, toString(s.code()),
                       same ? "" : " and state/covariance changed");
    };

    MeasVector z_nan = fx.z;
    z_nan(1) = kNaN;
    expect("NaN z", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.update(fx.meas, z_nan, fx.R); });
    MeasVector z_inf = fx.z;
    z_inf(0) = kInf;
    expect("Inf z", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.update(fx.meas, z_inf, fx.R); });
    MeasMatrix R_nan = fx.R;
    R_nan(1, 1) = kNaN;
    expect("NaN R", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.update(fx.meas, fx.z, R_nan); });
    MeasMatrix R_indef = fx.R;
    R_indef(1, 1) = -1.0;
    expect("indefinite R", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.update(fx.meas, fx.z, R_indef); });
    const MeasMatrix R_zero = MeasMatrix::Zero(2, 2);
    expect("zero R", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.update(fx.meas, fx.z, R_zero); });
    MeasMatrix R_asym = fx.R;
    R_asym(0, 1) = 0.5;
    expect("asymmetric R", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.update(fx.meas, fx.z, R_asym); });
    const MeasVector z3 = MeasVector::Ones(3);
    expect("z of wrong size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.update(fx.meas, z3, fx.R); });
    const MeasMatrix R3 = MeasMatrix::Identity(3, 3);
    expect("R of wrong size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.update(fx.meas, fx.z, R3); });
    const LinearMeasurementModel meas5(MeasJacobian::Identity(2, 5));
    expect("measurement model for another state size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.update(meas5, fx.z, fx.R); });
    expect("measurement model returning NaN", StatusCode::NumericalFailure,
           [&](Filter& f) { return f.update(NanMeasurement(), fx.z, fx.R); });
    expect("measurement model returning the wrong size", StatusCode::NumericalFailure,
           [&](Filter& f) { return f.update(ShortMeasurement(), fx.z, fx.R); });

    for (double dt : {0.0, -0.1, kNaN, kInf, -kInf}) {
      expect(format("dt = %g", dt).c_str(), StatusCode::InvalidTimeStep,
             [&](Filter& f) { return f.predict(fx.process, fx.Q, dt); });
    }
    const StateMatrix Q3 = StateMatrix::Identity(3, 3);
    expect("Q of wrong size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.predict(fx.process, Q3, 0.5); });
    StateMatrix Q_nan = fx.Q;
    Q_nan(2, 2) = kNaN;
    expect("NaN Q", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.predict(fx.process, Q_nan, 0.5); });
    StateMatrix Q_indef = fx.Q;
    Q_indef(3, 3) = -1.0;
    expect("indefinite Q", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.predict(fx.process, Q_indef, 0.5); });
    const LinearProcessModel process5(StateMatrix::Identity(5, 5));
    expect("process model of another size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.predict(process5, StateMatrix::Identity(5, 5), 0.5); });
    expect("process model returning NaN", StatusCode::NumericalFailure,
           [&](Filter& f) { return f.predict(NanProcess(), fx.Q, 0.5); });
    expect("process model returning the wrong size", StatusCode::NumericalFailure,
           [&](Filter& f) { return f.predict(ShortProcess(), fx.Q, 0.5); });

    StateMatrix P_indef = fx.P0;
    P_indef(0, 0) = -1.0;
    expect("reset with indefinite P0", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.reset(fx.x0, P_indef); });
    StateVector x_nan = fx.x0;
    x_nan(3) = kNaN;
    expect("reset with NaN x0", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.reset(x_nan, fx.P0); });
    expect("reset with P0 of wrong size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.reset(fx.x0, StateMatrix::Identity(3, 3)); });
    expect("setState with NaN", StatusCode::NonFiniteInput,
           [&](Filter& f) { return f.setState(x_nan); });
    expect("setState of wrong size", StatusCode::DimensionMismatch,
           [&](Filter& f) { return f.setState(StateVector::Zero(3)); });
    expect("setState with indefinite P", StatusCode::NotPositiveDefinite,
           [&](Filter& f) { return f.setState(fx.x0, P_indef); });

    return result(kName, failed == 0, failed, 0.0,
                  failed == 0 ? format("%d cases rejected correctly", cases) : detail);
  });
}

}  // namespace imanav::filters
