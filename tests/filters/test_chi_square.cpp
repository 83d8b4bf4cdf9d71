#include <catch2/catch.hpp>
#include <cmath>

#include "imanav/filters/chi_square.hpp"

using namespace imanav::filters;
using Catch::Matchers::WithinRel;

TEST_CASE("normal quantiles", "[stats]") {
  CHECK(normalQuantile(0.5) == Approx(0.0).margin(1e-15));
  CHECK_THAT(normalQuantile(0.975), WithinRel(1.959963984540054, 1e-13));
  CHECK_THAT(normalQuantile(0.025), WithinRel(-1.959963984540054, 1e-13));
  CHECK_THAT(normalQuantile(1e-6), WithinRel(-4.753424308822899, 1e-12));
  CHECK(std::isnan(normalQuantile(0.0)));
  CHECK(std::isnan(normalQuantile(1.0)));
}

TEST_CASE("chi-square quantiles against tables", "[stats]") {
  CHECK_THAT(chiSquareQuantile(0.95, 2), WithinRel(-2.0 * std::log(0.05), 1e-11));
  CHECK_THAT(chiSquareQuantile(0.975, 1), WithinRel(5.023886187314888, 1e-10));
  CHECK_THAT(chiSquareQuantile(0.025, 1), WithinRel(9.820691171752e-4, 1e-8));
  CHECK_THAT(chiSquareQuantile(0.975, 10), WithinRel(20.48317735080739, 1e-10));
  CHECK_THAT(chiSquareQuantile(0.025, 10), WithinRel(3.246972780236841, 1e-10));
  CHECK_THAT(chiSquareQuantile(0.975, 200), WithinRel(241.0579, 1e-6));
  CHECK_THAT(chiSquareQuantile(0.025, 200), WithinRel(162.7280, 1e-6));
}

TEST_CASE("chi-square quantile inverts the CDF, also for many degrees of freedom", "[stats]") {
  for (double k : {1.0, 3.0, 8.0, 100.0, 10000.0, 20000.0}) {
    for (double p : {0.001, 0.025, 0.5, 0.975, 0.999}) {
      INFO("k " << k << " p " << p);
      CHECK_THAT(chiSquareCdf(chiSquareQuantile(p, k), k), WithinRel(p, 1e-9));
    }
  }
  // Wilson-Hilferty is accurate for large k: 4 +- 1.96 sqrt(8/5000) band check.
  const double k = 20000.0;
  const double z = normalQuantile(0.975), h = 2.0 / (9.0 * k);
  CHECK_THAT(chiSquareQuantile(0.975, k), WithinRel(k * std::pow(1 - h + z * std::sqrt(h), 3), 1e-6));
}
