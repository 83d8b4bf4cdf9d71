// The error model (eqs. 2-4) must describe how the strapdown mechanization's
// errors actually evolve: same sign conventions, same state order.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/error_model.hpp"
#include "imanav/nav/strapdown.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vector9d actualError(const NavState& est, const NavState& truth) {
  Vector9d x;
  x.segment<3>(0) = attitudeError(est.q_nb, truth.q_nb);
  x.segment<3>(3) = est.vel_enu - truth.vel_enu;
  x.segment<3>(6) = est.llh - truth.llh;
  return x;
}

ErrorModelContext contextOf(const NavState& nominal, const ImuMeasurement& m, const SensorErrorResidual& r) {
  ErrorModelContext c;
  c.llh = nominal.llh;
  c.vel_enu = nominal.vel_enu;
  c.c_bn = nominal.q_nb.toRotationMatrix();
  c.f_b = m.accel;
  c.w_ib_b = m.gyro;
  c.residual = r;
  return c;
}

}  // namespace

TEST_CASE("error model: predicts the strapdown error growth during a turn", "[error_model]") {
  MotionDefinition def;
  def.initial_llh = Vector3d(31 * kDeg, 121 * kDeg, 500);
  def.initial_speed = 40;
  def.initial_attitude.yaw = 30 * kDeg;
  MotionSegment turn;
  turn.type = SegmentType::kTurn;
  turn.duration = 20;
  turn.heading_change = 90 * kDeg;
  def.segments = {turn};
  const std::vector<TruthSample> truth = generateTrajectory(def);

  // Initial errors and a residual sensor error (bias + scale), the B u of eq. (5).
  const Vector3d phi0(1e-3, -1.5e-3, 3e-3), dv0(0.1, -0.05, 0.03), dpos0(2e-7, -3e-7, 2.0);
  SensorErrorResidual r;
  r.gyro_bias = Vector3d(2e-5, -1e-5, 3e-5);
  r.accel_bias = Vector3d(0.01, -0.02, 0.015);
  r.accel_matrix = Eigen::Matrix3d(Vector3d(1e-3, -2e-3, 5e-4).asDiagonal());
  r.gyro_matrix = Eigen::Matrix3d(Vector3d(5e-4, 1e-3, -1e-3).asDiagonal());

  NavState est = truth[0].nav;
  est.q_nb = quatFromRotationVector(-phi0) * est.q_nb;
  est.vel_enu += dv0;
  est.llh += dpos0;
  Strapdown sd;
  sd.initialize(est);
  Vector9d x = actualError(est, truth[0].nav);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    ImuMeasurement m;
    m.t = truth[k].nav.t;
    m.gyro = (Eigen::Matrix3d::Identity() + r.gyro_matrix) * truth[k].w_ib_b + r.gyro_bias;
    m.accel = (Eigen::Matrix3d::Identity() + r.accel_matrix) * truth[k].f_b + r.accel_bias;
    const NavState before = sd.state();
    sd.update(m);
    if (k > 0) {
      x = errorPropagateHeun(x, contextOf(before, m, r), contextOf(sd.state(), m, r), toSeconds(m.t - before.t));
    }
  }
  const Vector9d actual = actualError(sd.state(), truth.back().nav);
  const Vector9d change = actual - actualError(est, truth[0].nav);
  INFO("actual    " << actual.transpose());
  INFO("predicted " << x.transpose());
  // The errors grew substantially over 20 s ...
  CHECK(change.segment<3>(3).norm() > 0.3);
  // ... and the model tracks them to within 1 % of the change: the
  // neglected terms are second order in the errors (|phi| ~ 3e-3, and
  // dV/V ~ 1e-2), and the mechanization's own integration error is < 1e-6.
  for (int i = 0; i < 9; ++i) {
    const int block = i / 3;
    const double scale = change.segment<3>(3 * block).norm();
    CHECK(std::abs(actual(i) - x(i)) < 1e-2 * scale);
  }
}
