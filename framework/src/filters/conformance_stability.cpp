// Long-run covariance health on a weakly observable model.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <limits>

#include "conformance_util.hpp"
#include "imanav/base/gaussian.hpp"
#include "imanav/filters/detail/input_checks.hpp"

namespace imanav::filters {

using namespace conformance;

CheckResult checkCovarianceStability(const FilterFactory& make, const StabilityCheckOptions& o) {
  static constexpr const char* kName = "covariance_stays_spd";
  return guarded(kName, [&] {
    // State [p, v, b]: position, velocity, slowly drifting bias; only p + b is
    // measured, with sigma 1e-3 against a prior sigma of 10, so p - b is
    // (almost) unobservable and P has a condition number around 1e8.
    const double dt = 0.1;
    StateMatrix F = StateMatrix::Identity(3, 3);
    F(0, 1) = dt;
    StateMatrix Q = StateMatrix::Zero(3, 3);
    Q(0, 0) = 1e-4 * dt * dt * dt / 3.0;
    Q(0, 1) = Q(1, 0) = 1e-4 * dt * dt / 2.0;
    Q(1, 1) = 1e-4 * dt;
    Q(2, 2) = 1e-12 * dt;
    MeasJacobian H(1, 3);
    H << 1.0, 0.0, 1.0;
    MeasMatrix R(1, 1);
    R << 1e-6;
    const LinearProcessModel process(F);
    const LinearMeasurementModel meas(H);

    StateVector x = StateVector::Zero(3);
    StateMatrix P = StateMatrix::Zero(3, 3);
    P.diagonal() << 100.0, 1.0, 100.0;

    GaussianRng rng(o.seed);
    const StateMatrix LQ = Q.llt().matrixL();
    const StateMatrix L0 = P.llt().matrixL();
    StateVector truth = x + rng.sample(L0);

    auto f = build(make);
    FilterStatus s = f->reset(x, P);
    if (!s.ok()) return result(kName, false, 1.0, 0.0, s.message());

    long failed = 0;
    std::string first;
    double min_ratio = std::numeric_limits<double>::infinity();
    double max_asym = 0.0;
    Eigen::LLT<StateMatrix> llt(3);
    Eigen::SelfAdjointEigenSolver<StateMatrix> eig(3);
    auto note = [&](long k, const char* what) {
      if (failed++ == 0) first = format("step %ld: %s", k, what);
    };
    auto inspect = [&](long k) {
      const StateMatrix Pk = f->covariance();
      const double asym = detail::relativeAsymmetry(Pk);
      max_asym = worse(max_asym, asym);
      if (!Pk.allFinite()) return note(k, "P not finite");
      if (!(asym <= 1e-9)) return note(k, "P not symmetric");
      llt.compute(Pk);
      if (llt.info() != Eigen::Success) return note(k, "Cholesky of P failed");
      eig.compute(Pk, Eigen::EigenvaluesOnly);
      const double lo = eig.eigenvalues()(0), hi = eig.eigenvalues()(2);
      if (!(lo > 0.0)) return note(k, "P has a non-positive eigenvalue");
      min_ratio = std::min(min_ratio, lo / hi);
    };
    for (long k = 0; k < o.steps; ++k) {
      truth = F * truth + rng.sample(LQ);
      MeasVector z = H * truth;
      z(0) += 1e-3 * rng();
      s = f->predict(process, Q, dt);
      if (!s.ok()) note(k, s.message());
      inspect(k);
      s = f->update(meas, z, R);
      if (!s.ok()) note(k, s.message());
      inspect(k);
    }
    return result(kName, failed == 0, static_cast<double>(failed), 0.0,
                  format("%ld steps; min eig(P)/max eig(P) = %.3g; max asymmetry %.3g%s%s",
                         o.steps, min_ratio, max_asym, first.empty() ? "" : "; first failure ",
                         first.c_str()));
  });
}

}  // namespace imanav::filters
