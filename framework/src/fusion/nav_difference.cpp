#include "imanav/fusion/nav_difference.hpp"

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::fusion {

Vector9d errorState(const nav::NavState& est, const nav::NavState& ref) {
  Vector9d x;
  x.head<3>() = nav::attitudeError(est.q_nb, ref.q_nb);
  x.segment<3>(3) = est.vel_enu - ref.vel_enu;
  x(6) = est.llh.x() - ref.llh.x();
  x(7) = nav::wrapAngle(est.llh.y() - ref.llh.y());
  x(8) = est.llh.z() - ref.llh.z();
  return x;
}

nav::NavState correctNav(const nav::NavState& est, const Vector9d& x) {
  nav::NavState out = correctNav6(est, x.tail<6>());
  out.q_nb = (nav::quatFromRotationVector(x.head<3>()) * est.q_nb).normalized();
  return out;
}

nav::NavState correctNav6(const nav::NavState& est, const Vector6d& x) {
  nav::NavState out = est;
  out.vel_enu -= x.head<3>();
  out.llh -= x.tail<3>();
  out.llh.y() = nav::wrapAngle(out.llh.y());
  return out;
}

Vector9d metricError(const Vector9d& x, const Eigen::Vector3d& llh) {
  return nav::measurementDiagonalLocal(llh.x(), llh.z()).cwiseProduct(x);
}

nav::NavState meanState(const nav::NavState* states, const bool* use, int n) {
  int first = -1;
  for (int i = 0; i < n && first < 0; ++i)
    if (use[i]) first = i;
  if (first < 0) return states[0];
  const nav::NavState& base = states[first];
  Vector9d sum = Vector9d::Zero();
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    sum += errorState(states[i], base);
    ++count;
  }
  // mean error of the states relative to base: the mean state is base "plus" it.
  return correctNav(base, -sum / count);
}

}  // namespace imanav::fusion
