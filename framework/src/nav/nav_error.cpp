#include "imanav/nav/nav_error.hpp"

#include <algorithm>
#include <cmath>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::nav {

NavError navError(const NavState& estimate, const NavState& truth) {
  NavError e;
  e.attitude = attitudeError(estimate.q_nb, truth.q_nb);
  e.velocity = estimate.vel_enu - truth.vel_enu;
  const double lat = truth.llh.x();
  const double h = truth.llh.z();
  const double dlat = estimate.llh.x() - truth.llh.x();
  const double dlon = wrapAngle(estimate.llh.y() - truth.llh.y());
  e.position = {dlon * (normalRadius(lat) + h) * std::cos(lat), dlat * (meridianRadius(lat) + h),
                estimate.llh.z() - h};
  return e;
}

void ErrorChannelStats::add(double magnitude) {
  ++count;
  sum_sq += magnitude * magnitude;
  max = std::max(max, magnitude);
  last = magnitude;
}

std::optional<double> ErrorChannelStats::rmse() const {
  if (count == 0) return std::nullopt;
  return std::sqrt(sum_sq / static_cast<double>(count));
}

void NavErrorStats::add(const NavError& e, bool has_attitude, bool has_velocity) {
  if (has_attitude) attitude.add(e.attitude.norm());  // eq. (29)
  if (has_velocity) velocity.add(e.velocity.norm());
  position.add(e.position.norm());
  horizontal.add(e.position.head<2>().norm());
}

}  // namespace imanav::nav
