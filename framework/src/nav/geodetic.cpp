#include "imanav/nav/geodetic.hpp"

#include <cmath>

#include "imanav/nav/earth.hpp"

namespace imanav::nav {

Eigen::Vector3d llhToEcef(const Eigen::Vector3d& llh) {
  const double rn = normalRadius(llh.x());
  const double cl = std::cos(llh.x()), sl = std::sin(llh.x());
  return {(rn + llh.z()) * cl * std::cos(llh.y()), (rn + llh.z()) * cl * std::sin(llh.y()),
          (rn * (1.0 - wgs84::kE2) + llh.z()) * sl};
}

Eigen::Vector3d ecefToLlh(const Eigen::Vector3d& ecef) {
  const double p = std::hypot(ecef.x(), ecef.y());
  const double lon = std::atan2(ecef.y(), ecef.x());
  double lat = std::atan2(ecef.z(), p * (1.0 - wgs84::kE2));
  double h = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double sl = std::sin(lat), cl = std::cos(lat);
    const double rn = normalRadius(lat);
    // Height along the ellipsoid normal, valid at any latitude (no 1/cos L).
    h = p * cl + ecef.z() * sl - wgs84::kA * std::sqrt(1.0 - wgs84::kE2 * sl * sl);
    const double next = std::atan2(ecef.z(), p * (1.0 - wgs84::kE2 * rn / (rn + h)));
    const bool done = std::abs(next - lat) < 1e-14;
    lat = next;
    if (done) break;
  }
  const double sl = std::sin(lat);
  h = p * std::cos(lat) + ecef.z() * sl - wgs84::kA * std::sqrt(1.0 - wgs84::kE2 * sl * sl);
  return {lat, lon, h};
}

Eigen::Matrix3d rotationEcefToEnu(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d c;
  c << -so, co, 0.0,  //
      -sl * co, -sl * so, cl,  //
      cl * co, cl * so, sl;
  return c;
}

Eigen::Matrix3d llhCovarianceToEnu(const Eigen::Vector3d& llh, const Eigen::Matrix3d& p_llh) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 1) = (normalRadius(llh.x()) + llh.z()) * std::cos(llh.x());
  j(1, 0) = meridianRadius(llh.x()) + llh.z();
  j(2, 2) = 1.0;
  return j * p_llh * j.transpose();
}

}  // namespace imanav::nav
