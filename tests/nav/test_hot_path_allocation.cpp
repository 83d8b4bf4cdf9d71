// The hot paths (strapdown update, error model, per-sample noise) must not
// allocate. Global operator new is replaced for this test binary by a counting
// wrapper around malloc; the counter is only read inside this test.
#include <catch2/catch.hpp>
#include <atomic>
#include <cstdlib>
#include <new>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC flags free() inside a replaced operator delete as mismatched although
// the matching operator new above uses malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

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

  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    m.t = static_cast<imanav::Timestamp>(k) * 10'000'000;
    const ImuMeasurement raw = sim.apply(m, 0.01);
    sd.update(raw);
    x = errorPropagateHeun(x, ctx, 0.01);
    const Matrix9d phi = errorTransition(x, ctx, ctx, 0.01);
    sink += phi(0, 0) + x(0);
  }
  const long after = g_allocations.load();
  CHECK(after - before == 0);
  CHECK(sd.state().t == imanav::Timestamp{999} * 10'000'000);
  CHECK(std::isfinite(sink));
  // The counter works: a std::vector allocates.
  const long v0 = g_allocations.load();
  std::vector<double> v(100);
  CHECK(g_allocations.load() - v0 >= 1);
}
