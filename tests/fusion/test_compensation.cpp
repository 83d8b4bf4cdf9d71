// Layer 2 algebra, eqs. (21)-(23), on synthetic solutions with exact
// layer-1 estimates.
#include <catch2/catch.hpp>

#include "imanav/fusion/compensation.hpp"
#include "imanav/nav/attitude.hpp"

using namespace imanav;
using namespace imanav::fusion;

namespace {

struct Array {
  nav::NavState truth, gps;
  nav::NavState nav[4];
  Vector9d xhat[4];  // exact relative errors nav_i minus nav_ref
  Vector9d err[4];   // absolute errors
  bool inc[4] = {true, true, true, true};
};

Array makeArray() {
  Array a;
  a.truth.q_nb = nav::quatFromEuler({1.0, 0.05, 0.02});
  a.truth.vel_enu = {30, 10, 1};
  a.truth.llh = {0.55, 2.1, 800};
  for (int i = 0; i < 4; ++i) {
    a.err[i] << 1e-3 * (i + 1), -5e-4 * i, 2e-3 * (i - 1.5), 0.1 * i, -0.2 * (i - 2), 0.05, 1e-7 * (i - 1), 2e-7 * i, 1.0 * i;
    a.nav[i] = correctNav(a.truth, -a.err[i]);
  }
  for (int i = 0; i < 4; ++i) a.xhat[i] = errorState(a.nav[i], a.nav[0]);
  Vector9d gerr;
  gerr << 0, 0, 0, 0.05, -0.02, 0.01, 3e-7, -1e-7, 2.0;
  a.gps = correctNav(a.truth, -gerr);
  return a;
}

Vector6d meanAbsError(const Array& a) {
  Vector6d m = Vector6d::Zero();
  for (int i = 0; i < 4; ++i) m += a.err[i].tail<6>() / 4.0;
  return m;
}

}  // namespace

TEST_CASE("fusion: eq. (22) as printed returns the reference solution", "[fusion][layer2]") {
  const Array a = makeArray();
  ImaCompensation c(4, 0, {Eq22Mode::kAsPrinted, OffsetMode::kHoldRaw});
  const nav::NavState& y = c.fuse(a.nav, a.xhat, a.inc);
  CHECK(errorState(y, a.nav[0]).norm() < 1e-9);
}

TEST_CASE("fusion: eq. (22) centroid mode is the mean of all solutions", "[fusion][layer2]") {
  const Array a = makeArray();
  ImaCompensation c(4, 0, {Eq22Mode::kCentroid, OffsetMode::kFeedback});
  const Vector9d e = errorState(c.fuse(a.nav, a.xhat, a.inc), a.truth);
  CHECK((e.tail<6>() - meanAbsError(a)).norm() < 1e-8);
  // Excluding IMU 2 (and even the reference) removes it from the mean.
  bool inc[4] = {false, true, false, true};
  const Vector9d e2 = errorState(c.fuse(a.nav, a.xhat, inc), a.truth);
  CHECK((e2.tail<6>() - 0.5 * (a.err[1] + a.err[3]).tail<6>()).norm() < 1e-8);
}

TEST_CASE("fusion: eqs. (21)+(23) literally leave the GNSS solution", "[fusion][layer2]") {
  const Array a = makeArray();
  ImaCompensation c(4, 0, {Eq22Mode::kCentroid, OffsetMode::kHoldRaw});
  c.fuse(a.nav, a.xhat, a.inc);
  const Vector6d dy = c.updateOffset(a.nav, a.inc, a.gps);
  // eq. (21): mean IMU error minus the GNSS error.
  CHECK((dy - (meanAbsError(a) - errorState(a.gps, a.truth).tail<6>())).norm() < 1e-8);
  // eq. (23): the IMA average cancels, Y*_IMA = Y_GPS (velocity, position).
  CHECK(errorState(c.compensated(), a.gps).tail<6>().norm() < 1e-8);
  // Feedback mode reports dY but does not apply it.
  ImaCompensation f(4, 0, {Eq22Mode::kCentroid, OffsetMode::kFeedback});
  f.fuse(a.nav, a.xhat, a.inc);
  f.updateOffset(a.nav, a.inc, a.gps);
  CHECK(f.appliedOffset().norm() == 0.0);
  CHECK(errorState(f.compensated(), f.fused()).norm() == 0.0);
}
