#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/geodetic.hpp"
#include "imanav/nav/local_frame.hpp"

using namespace imanav::nav;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_CASE("geodetic: known ECEF points", "[geodetic]") {
  CHECK((llhToEcef({0, 0, 0}) - Vector3d(wgs84::kA, 0, 0)).norm() < 1e-9);
  CHECK((llhToEcef({90 * kDeg, 0, 0}) - Vector3d(0, 0, wgs84::kB)).norm() < 1e-6);
  CHECK((llhToEcef({0, 90 * kDeg, 100}) - Vector3d(0, wgs84::kA + 100, 0)).norm() < 1e-6);
  const Vector3d pole = ecefToLlh({0, 0, -wgs84::kB - 50});
  CHECK(pole.x() == Approx(-90 * kDeg).margin(1e-14));
  CHECK(pole.z() == Approx(50).margin(1e-6));
}

TEST_CASE("geodetic: LLH -> ECEF -> LLH round trip", "[geodetic]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> lat(-89.999, 89.999), lon(-180, 180), h(-500, 50000);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d llh(lat(rng) * kDeg, lon(rng) * kDeg, h(rng));
    const Vector3d back = ecefToLlh(llhToEcef(llh));
    CHECK(std::abs(back.x() - llh.x()) < 1e-12);
    CHECK(std::abs(wrapAngle(back.y() - llh.y())) < 1e-12);
    CHECK(std::abs(back.z() - llh.z()) < 1e-6);
  }
}

TEST_CASE("geodetic: a [dL dlambda dh] covariance in ENU metres", "[geodetic]") {
  const Vector3d llh(60 * kDeg, 10 * kDeg, 1000.0);
  const double rm = meridianRadius(llh.x()) + llh.z();
  const double rn_cos = (normalRadius(llh.x()) + llh.z()) * 0.5;  // cos 60 deg
  // sigma_N 3 m, sigma_E 2 m, sigma_U 5 m, correlation 0.5 between latitude and longitude.
  const double s_lat = 3.0 / rm, s_lon = 2.0 / rn_cos;
  Eigen::Matrix3d p;
  p << s_lat * s_lat, 0.5 * s_lat * s_lon, 0.0,  //
      0.5 * s_lat * s_lon, s_lon * s_lon, 0.0,    //
      0.0, 0.0, 25.0;
  const Eigen::Matrix3d enu = llhCovarianceToEnu(llh, p);
  CHECK(enu(0, 0) == Approx(4.0).epsilon(1e-12));
  CHECK(enu(1, 1) == Approx(9.0).epsilon(1e-12));
  CHECK(enu(2, 2) == Approx(25.0).epsilon(1e-12));
  CHECK(enu(0, 1) == Approx(3.0).epsilon(1e-12));  // 0.5 * 2 m * 3 m
  CHECK(enu(1, 0) == enu(0, 1));
  CHECK(enu(0, 2) == 0.0);
  // The same as propagating a small difference through llhDeltaToEnu.
  const Vector3d d(1e-7, -2e-7, 3.0);
  const Vector3d e = llhDeltaToEnu(llh, d);
  const Eigen::Matrix3d one = llhCovarianceToEnu(llh, d * d.transpose());
  CHECK((one - e * e.transpose()).norm() < 1e-9 * (e * e.transpose()).norm());
}

TEST_CASE("local frame: directions, curvature and round trip", "[geodetic]") {
  const Vector3d origin(31 * kDeg, 121.5 * kDeg, 10.0);
  const LocalFrame frame(origin);
  CHECK(frame.toEnu(origin).norm() < 1e-8);
  const double rm = meridianRadius(origin.x()) + origin.z();
  const double rn = normalRadius(origin.x()) + origin.z();
  // 1 km north along the meridian: the point drops below the tangent plane by d^2/(2R).
  const Vector3d north = frame.toEnu(origin + Vector3d(1000.0 / rm, 0, 0));
  CHECK(north.x() == Approx(0).margin(1e-6));
  CHECK(north.y() == Approx(1000).margin(1e-3));
  CHECK(north.z() == Approx(-1000.0 * 1000.0 / (2 * rm)).margin(1e-3));
  const Vector3d east = frame.toEnu(origin + Vector3d(0, 1000.0 / (rn * std::cos(origin.x())), 0));
  CHECK(east.x() == Approx(1000).margin(1e-3));
  CHECK(east.y() > 0.0);  // meridian convergence: a parallel curves north of the tangent east axis
  CHECK(frame.toEnu(origin + Vector3d(0, 0, 25)).z() == Approx(25).margin(1e-9));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-20000, 20000);
  for (int i = 0; i < 200; ++i) {
    const Vector3d enu(u(rng), u(rng), u(rng) / 10);
    CHECK((frame.toEnu(frame.toLlh(enu)) - enu).norm() < 1e-6);
  }
}
