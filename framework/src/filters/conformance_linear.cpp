// Linear-Gaussian check: every filter must reduce to the Kalman filter.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "conformance_util.hpp"
#include "imanav/base/gaussian.hpp"
#include "imanav/filters/benchmarks.hpp"

namespace imanav::filters {

using namespace conformance;

CheckResult checkLinearGaussian(const FilterFactory& make, const LinearCheckOptions& o) {
  static constexpr const char* kName = "linear_gaussian_equals_kf";
  return guarded(kName, [&] {
    const double dt = o.dt;
    const StateMatrix F = ConstantVelocity2D::transition(dt);
    const StateMatrix Q = ConstantVelocity2D::processNoise(0.2, dt);
    MeasJacobian H = MeasJacobian::Zero(2, 4);
    H(0, 0) = 1.0;
    H(1, 1) = 1.0;
    MeasMatrix R(2, 2);
    R << 0.25, 0.05, 0.05, 0.36;
    const LinearProcessModel process(F);
    const LinearMeasurementModel meas(H);

    StateVector x(4);
    x << 10.0, -5.0, 1.0, 0.5;
    StateMatrix P = StateMatrix::Zero(4, 4);
    P.diagonal() << 4.0, 4.0, 1.0, 1.0;
    P(0, 2) = P(2, 0) = 0.5;

    GaussianRng rng(o.seed);
    const StateMatrix LQ = Q.llt().matrixL();
    const MeasMatrix LR = R.llt().matrixL();
    const StateMatrix L0 = P.llt().matrixL();
    StateVector truth = x + rng.sample(L0);

    auto f = build(make);
    FilterStatus s = f->reset(x, P);
    if (!s.ok()) return result(kName, false, 0.0, o.tolerance, s.message());

    double worst = 0.0;
    auto compare = [&] {
      worst = worse(worst, (f->state() - x).cwiseAbs().maxCoeff());
      worst = worse(worst, (f->covariance() - P).cwiseAbs().maxCoeff());
    };
    for (int k = 0; k < o.steps; ++k) {
      truth = F * truth + rng.sample(LQ);
      const MeasVector z = H * truth + rng.sample(LR);

      // Textbook Kalman filter.
      x = F * x;
      P = F * P * F.transpose() + Q;
      s = f->predict(process, Q, dt);
      if (!s.ok()) return result(kName, false, worst, o.tolerance, s.message());
      compare();

      const MeasMatrix S = H * P * H.transpose() + R;
      const GainMatrix K = P * H.transpose() * S.inverse();
      const MeasVector nu = z - H * x;
      const double nis = nu.dot(S.inverse() * nu);
      x = x + K * nu;
      P = (StateMatrix::Identity(4, 4) - K * H) * P;
      s = f->update(meas, z, R);
      if (!s.ok()) return result(kName, false, worst, o.tolerance, s.message());
      compare();
      worst = worse(worst, std::abs(f->lastNis() - nis) / std::max(1.0, nis));
    }
    return result(kName, worst <= o.tolerance, worst, o.tolerance,
                  format("max |x - x_kf|, |P - P_kf| and relative |NIS - NIS_kf| over %d steps", o.steps));
  });
}

}  // namespace imanav::filters
