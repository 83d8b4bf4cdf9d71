#include "conformance_scenario.hpp"

#include <Eigen/Cholesky>

#include "imanav/base/gaussian.hpp"
#include "imanav/filters/benchmarks.hpp"

namespace imanav::filters::conformance {

FilterStatus RangeBearingScenario::runImpl(Filter& f, std::uint64_t seed, int steps,
                                           void (*observe)(void*, int, const StateVector&),
                                           void* ctx) const {
  const ConstantVelocity2D process;
  const RangeBearing meas;
  const StateMatrix Q = ConstantVelocity2D::processNoise(q, dt);
  MeasMatrix R = MeasMatrix::Zero(2, 2);
  R(0, 0) = sigma_range * sigma_range;
  R(1, 1) = sigma_bearing * sigma_bearing;

  StateVector mean(4);
  mean << 150.0, 100.0, -2.0, 1.5;
  StateMatrix P0 = StateMatrix::Zero(4, 4);
  P0.diagonal() << sigma_pos0 * sigma_pos0, sigma_pos0 * sigma_pos0, sigma_vel0 * sigma_vel0,
      sigma_vel0 * sigma_vel0;

  GaussianRng rng(seed);
  const StateMatrix LQ = Q.llt().matrixL();
  const MeasMatrix LR = R.llt().matrixL();
  const StateMatrix L0 = P0.llt().matrixL();
  StateVector truth = mean + rng.sample(L0);

  FilterStatus s = f.reset(mean, P0);
  if (!s.ok()) return s;
  StateVector next;
  MeasVector z;
  for (int k = 0; k < steps; ++k) {
    process.propagate(truth, dt, next);
    truth = next + rng.sample(LQ);
    meas.predict(truth, z);
    z += rng.sample(LR);
    s = f.predict(process, Q, dt);
    if (!s.ok()) return s;
    s = f.update(meas, z, R);
    if (!s.ok()) return s;
    observe(ctx, k, truth);
  }
  return s;
}

}  // namespace imanav::filters::conformance
