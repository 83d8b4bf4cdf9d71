// The hot paths (strapdown update, error model, per-sample noise) must not
// allocate: every heap allocation (operator new and the C allocator) is
// counted by the tests' allocation counter (tests/alloc_counter.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"

using namespace imanav::nav;
using Eigen::Vector3d;

TEST_CASE("hot paths: no heap allocation per sample", "[allocation]") {
  NavState s0;
  s0.llh = Vector3d(0.5, 2.0, 100.0);
  s0.vel_enu = Vector3d(20, 10, 1);
  s0.q_nb = quatFromEuler({0.3, 0.05, -0.1});
  Strapdown sd;
  sd.initialize(s0);
  ImuMeasurement m;
  m.gyro = Vector3d(0.01, -0.02, 0.05);
  m.accel = Vector3d(0.1, 0.3, 9.8);
  ImuNoiseModel noise;
  noise.gyro = {1e-4, 1e-5, 100.0, 1e-6, 1e-7, 10.0};
  noise.accel = {1e-3, 1e-4, 100.0, 1e-5, 1e-5, 100.0};
  ImuSimulator sim(ImuDeterministicErrors{}, noise, 3);
  ErrorModelContext ctx;
  ctx.llh = s0.llh;
  ctx.vel_enu = s0.vel_enu;
  ctx.f_b = m.accel;
  ctx.w_ib_b = m.gyro;
  Vector9d x = Vector9d::Constant(1e-4);

  alloc_counter::start();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    m.t = static_cast<imanav::Timestamp>(k) * 10'000'000;
    const ImuMeasurement raw = sim.apply(m, 0.01);
    sd.update(raw);
    x = errorPropagateHeun(x, ctx, 0.01);
    const Matrix9d phi = errorTransition(x, ctx, ctx, 0.01);
    sink += phi(0, 0) + x(0);
  }
  CHECK(alloc_counter::stop() == 0);
  CHECK(sd.state().t == imanav::Timestamp{999} * 10'000'000);
  CHECK(std::isfinite(sink));
  // The counter works: a std::vector allocates.
  alloc_counter::start();
  std::vector<double> v(100);
  CHECK(alloc_counter::stop() >= 1);
}
