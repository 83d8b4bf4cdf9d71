// errorPropagateHeunPoints / errorPropagateHeun6Points (four error states per
// vector of lanes, then a pair, then a single one) against the one-state
// Heun steps: equal bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/error_model.hpp"

using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ErrorModelContext context(double lat_deg, double speed, bool prepared) {
  ErrorModelContext c;
  c.llh = Vector3d(lat_deg * kDeg, 121.5 * kDeg, 800.0);
  c.vel_enu = Vector3d(speed, -0.6 * speed, 3.0);
  c.c_bn = dcmFromEuler({120 * kDeg, 6 * kDeg, 15 * kDeg});
  c.f_b = Vector3d(0.4, 1.2, 10.3);
  c.w_ib_b = Vector3d(0.02, -0.05, 0.11);
  c.residual.accel_bias = Vector3d(0.01, -0.02, 0.005);
  c.residual.gyro_bias = Vector3d(1e-4, -2e-4, 5e-5);
  if (prepared) prepareErrorContext(c);
  return c;
}

bool sameBits(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

// count random error states of dimension dim, column-major; every third has
// a latitude error beyond the series range (1e-3 rad) and one lane of some
// pairs is in range, the other not.
std::vector<double> randomStates(int dim, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(dim) * count);
  const int lat = dim == 9 ? 6 : 3;
  for (int k = 0; k < count; ++k) {
    double* p = x.data() + static_cast<std::size_t>(k) * dim;
    for (int i = 0; i < dim; ++i) p[i] = (i < dim - 6 ? 1e-3 : 1.0) * g(rng);
    p[lat] = (k % 3 == 2 ? 3e-3 : 1e-5) * g(rng);
    p[lat + 1] = 1e-5 * g(rng);
    p[lat + 2] = 10.0 * g(rng);
  }
  return x;
}

}  // namespace

TEST_CASE("Heun steps of many error states equal the one-state steps bit for bit", "[error_model]") {
  const double dt = 0.01;
  for (const bool prepared : {true, false}) {
    const ErrorModelContext c0 = context(31.0, 40.0, prepared), c1 = context(31.0001, 40.5, prepared);
    for (const int count : {1, 2, 3, 4, 5, 7, 18, 19}) {
      CAPTURE(prepared, count);
      const std::vector<double> x9 = randomStates(9, count, 7 + count);
      std::vector<double> y9(x9.size());
      errorPropagateHeunPoints(x9.data(), count, c0, c1, dt, y9.data());
      for (int k = 0; k < count; ++k) {
        const Vector9d one = errorPropagateHeun(Eigen::Map<const Vector9d>(x9.data() + 9 * k), c0, c1, dt);
        CHECK(sameBits(one.data(), y9.data() + 9 * k, 9));
      }
      const std::vector<double> x6 = randomStates(6, count, 100 + count);
      std::vector<double> y6(x6.size());
      errorPropagateHeun6Points(x6.data(), count, c0, c1, dt, y6.data());
      for (int k = 0; k < count; ++k) {
        const Vector6d one = errorPropagateHeun6(Eigen::Map<const Vector6d>(x6.data() + 6 * k), c0, c1, dt);
        CHECK(sameBits(one.data(), y6.data() + 6 * k, 6));
      }
    }
  }
}

TEST_CASE("A non-finite error state stays in its own lane", "[error_model]") {
  const ErrorModelContext c = context(31.0, 40.0, true);
  for (const int count : {2, 4}) {  // a lane pair, a lane quad
    CAPTURE(count);
    std::vector<double> x = randomStates(9, count, 3);
    x[4] = std::numeric_limits<double>::quiet_NaN();  // point 0, dV_N
    std::vector<double> y(x.size());
    errorPropagateHeunPoints(x.data(), count, c, c, 0.01, y.data());
    CHECK(std::isnan(y[4]));
    for (int k = 1; k < count; ++k) {
      const Vector9d other = errorPropagateHeun(Eigen::Map<const Vector9d>(x.data() + 9 * k), c, c, 0.01);
      CHECK(other.allFinite());
      CHECK(sameBits(other.data(), y.data() + 9 * k, 9));
    }
  }
}
