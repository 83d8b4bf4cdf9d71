#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "imanav/nav/earth.hpp"

using namespace imanav::nav;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_CASE("earth: radii of curvature at equator and pole", "[earth]") {
  const double a = wgs84::kA, b = wgs84::kB;
  CHECK(normalRadius(0.0) == Approx(a).epsilon(1e-15));
  CHECK(meridianRadius(0.0) == Approx(a * (1 - wgs84::kE2)).epsilon(1e-15));
  CHECK(meridianRadius(90 * kDeg) == Approx(a * a / b).epsilon(1e-14));
  CHECK(normalRadius(90 * kDeg) == Approx(a * a / b).epsilon(1e-14));
  CHECK(meridianRadius(0.0) == Approx(6335439.327).margin(1e-3));
}

TEST_CASE("earth: paper's eq. (4) radii are first-order approximations", "[earth]") {
  // The neglected terms are O(f^2 a) ~ 70 m; 150 m bounds them at any latitude
  // while still failing for a wrong sign or a wrong coefficient (O(f a) ~ 21 km).
  for (double lat = -90; lat <= 90; lat += 5) {
    CHECK(std::abs(meridianRadiusPaper(lat * kDeg) - meridianRadius(lat * kDeg)) < 150.0);
    CHECK(std::abs(normalRadiusPaper(lat * kDeg) - normalRadius(lat * kDeg)) < 150.0);
  }
}

TEST_CASE("earth: normal gravity (Somigliana + height)", "[earth]") {
  CHECK(normalGravity(0.0, 0.0) == Approx(9.7803253359).epsilon(1e-12));
  CHECK(normalGravity(90 * kDeg, 0.0) == Approx(9.8321849378).epsilon(1e-12));
  CHECK(normalGravity(45 * kDeg, 0.0) == Approx(9.806199203).margin(1e-8));
  // Free-air gradient about -3.086e-6 s^-2.
  CHECK(normalGravityHeightDerivative(45 * kDeg, 0.0) == Approx(-3.086e-6).epsilon(2e-3));
  const double h = 1000.0, step = 1.0;
  const double num = (normalGravity(0.5, h + step) - normalGravity(0.5, h - step)) / (2 * step);
  CHECK(normalGravityHeightDerivative(0.5, h) == Approx(num).epsilon(1e-9));
  CHECK(gravityEnu(0.5, 100.0).z() == -normalGravity(0.5, 100.0));
}

TEST_CASE("earth: earth rate and transport rate in ENU", "[earth]") {
  const double lat = 31 * kDeg;
  const Eigen::Vector3d wie = earthRateEnu(lat);
  CHECK(wie.norm() == Approx(wgs84::kOmegaIe).epsilon(1e-15));
  CHECK(wie.x() == 0.0);
  CHECK(wie.z() > 0.0);
  const Eigen::Vector3d llh(lat, 2.0, 500.0);
  // Flying north tilts the ENU frame about -East; flying east about North and Up.
  const Eigen::Vector3d wn = transportRateEnu(llh, {0, 50, 0});
  CHECK(wn.x() == Approx(-50 / (meridianRadius(lat) + 500)).epsilon(1e-15));
  CHECK(wn.y() == 0.0);
  const Eigen::Vector3d we = transportRateEnu(llh, {50, 0, 0});
  CHECK(we.y() == Approx(50 / (normalRadius(lat) + 500)).epsilon(1e-15));
  CHECK(we.z() == Approx(we.y() * std::tan(lat)).epsilon(1e-15));
  const Eigen::Vector3d r = llhRate(llh, {10, 20, 3});
  CHECK(r.x() == Approx(20 / (meridianRadius(lat) + 500)).epsilon(1e-15));
  CHECK(r.y() == Approx(10 / ((normalRadius(lat) + 500) * std::cos(lat))).epsilon(1e-15));
  CHECK(r.z() == 3.0);
  const Eigen::Vector3d d(1e-6, -2e-6, 4.0);
  CHECK((enuToLlhDelta(llh, llhDeltaToEnu(llh, d)) - d).norm() < 1e-18 + 1e-15 * d.norm());
}
