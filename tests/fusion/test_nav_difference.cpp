// Error-state algebra: sign conventions of eq. (2) and the metric rows of eq. (7).
#include <catch2/catch.hpp>

#include "imanav/fusion/nav_difference.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

using namespace imanav;
using namespace imanav::fusion;

namespace {

nav::NavState someState() {
  nav::NavState s;
  s.q_nb = nav::quatFromEuler({0.7, 0.1, -0.2});
  s.vel_enu = {20.0, -5.0, 1.0};
  s.llh = {0.546, 2.12, 500.0};
  return s;
}

}  // namespace

TEST_CASE("fusion: errorState and correctNav are inverse (estimate minus reference)", "[fusion][algebra]") {
  const nav::NavState ref = someState();
  Vector9d x;
  x << 1e-3, -2e-3, 5e-3, 0.3, -0.1, 0.05, 2e-7, -3e-7, 4.0;
  // est = ref "plus" x: correcting est by x must give ref back.
  nav::NavState est = correctNav(ref, -x);
  const Vector9d back = errorState(est, ref);
  CHECK((back - x).norm() < 1e-9);
  const nav::NavState again = correctNav(est, back);
  CHECK(nav::attitudeError(again.q_nb, ref.q_nb).norm() < 1e-12);
  CHECK((again.vel_enu - ref.vel_enu).norm() < 1e-12);
  CHECK((again.llh - ref.llh).cwiseAbs().maxCoeff() < 1e-9);
  // Velocity error sign: estimate minus reference.
  est = ref;
  est.vel_enu.x() += 1.0;
  CHECK(errorState(est, ref)(3) == Approx(1.0));
}

TEST_CASE("fusion: metricError rows are north, east, up metres (eq. 7)", "[fusion][algebra]") {
  const nav::NavState ref = someState();
  nav::NavState est = ref;
  est.llh.x() += 1e-6;  // north
  est.llh.y() += 2e-6;  // east
  const Vector9d m = metricError(errorState(est, ref), ref.llh);
  CHECK(m(6) == Approx(1e-6 * (nav::meridianRadius(ref.llh.x()) + ref.llh.z())));
  CHECK(m(7) == Approx(2e-6 * (nav::normalRadius(ref.llh.x()) + ref.llh.z()) * std::cos(ref.llh.x())));
  CHECK(m(8) == Approx(0.0).margin(1e-12));
}

TEST_CASE("fusion: meanState averages velocity, position and attitude", "[fusion][algebra]") {
  const nav::NavState a = someState();
  Vector9d d;
  d << 2e-3, 0, -4e-3, 1.0, 0, -2.0, 1e-6, 0, 10.0;
  const nav::NavState states[3] = {correctNav(a, -d), correctNav(a, d), correctNav(a, -3 * d)};
  const bool use[3] = {true, true, false};
  const nav::NavState m = meanState(states, use, 3);
  CHECK(errorState(m, a).norm() < 1e-9);
  const bool only_last[3] = {false, false, true};
  CHECK((errorState(meanState(states, only_last, 3), a) - 3 * d).norm() < 1e-8);
}
