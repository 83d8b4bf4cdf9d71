#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/error_model.hpp"

using namespace imanav::nav;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ErrorModelContext flyingContext() {
  ErrorModelContext c;
  c.llh = Vector3d(31 * kDeg, 121.5 * kDeg, 800.0);
  c.vel_enu = Vector3d(35.0, -22.0, 3.0);
  c.c_bn = dcmFromEuler({120 * kDeg, 6 * kDeg, 15 * kDeg});
  c.f_b = Vector3d(0.4, 1.2, 10.3);
  c.w_ib_b = Vector3d(0.02, -0.05, 0.11);
  c.residual.accel_matrix << 1e-3, 2e-4, -3e-4, -2e-4, -5e-4, 1e-4, 3e-4, -1e-4, 2e-3;
  c.residual.accel_bias = Vector3d(0.01, -0.02, 0.005);
  c.residual.gyro_matrix = 0.5 * c.residual.accel_matrix;
  c.residual.gyro_bias = Vector3d(1e-4, -2e-4, 5e-5);
  return c;
}

// Typical error magnitudes per state, used as difference steps and to scale
// the comparison (each column j of F times s_j has the units of its row).
Vector9d stateScale() {
  Vector9d s;
  s << 1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0, 1e-5, 1e-5, 10.0;
  return s;
}

Matrix9d numericJacobian(const Vector9d& x, const ErrorModelContext& c) {
  const Vector9d s = stateScale();
  Matrix9d J;
  for (int j = 0; j < 9; ++j) {
    const double h = 1e-2 * s(j);
    Vector9d xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    J.col(j) = (errorDynamics(xp, c) - errorDynamics(xm, c)) / (2 * h);
  }
  return J;
}

// Scaled comparison: |dF(i,j)| s_j <= tol * max_k |F(i,k)| s_k. The central
// difference with step h = 0.01 s_j has truncation error h^2 f'''/6, i.e. a
// relative 1e-5 of the curvature terms (which are themselves O(X/R) of the
// row), and rounding ~1e-16 |f| / h: both are below 1e-8 of the row scale,
// while any wrong term of F is at least ~1e-3 of its row (the smallest
// coupling kept, the gravity gradient 2g/R against 1/R terms).
void requireJacobianClose(const Matrix9d& analytic, const Matrix9d& numeric) {
  const Vector9d s = stateScale();
  for (int i = 0; i < 9; ++i) {
    double row = 0.0;
    for (int k = 0; k < 9; ++k) row = std::max(row, std::abs(analytic(i, k)) * s(k));
    for (int j = 0; j < 9; ++j) {
      INFO("F(" << i << "," << j << ") analytic " << analytic(i, j) << " numeric " << numeric(i, j));
      CHECK(std::abs(analytic(i, j) - numeric(i, j)) * s(j) <= 1e-8 * row);
    }
  }
}

// eq. (3)-(4) as printed, linear in X, with the three typos fixed and no
// gravity error: an independent transcription for comparison.
Matrix9d paperJacobian(const ErrorModelContext& c) {
  const double L = c.llh.x(), h = c.llh.z();
  const double rm = meridianRadius(L) + h, rn = normalRadius(L) + h;
  const double VE = c.vel_enu.x(), VN = c.vel_enu.y();
  const double w = wgs84::kOmegaIe, sL = std::sin(L), cL = std::cos(L), tL = std::tan(L);
  const Vector3d w_ie(0, w * cL, w * sL);
  const Vector3d w_en(-VN / rm, VE / rn, VE * tL / rn);
  // d(omega_ie), d(omega_en) as matrices acting on X.
  Eigen::Matrix<double, 3, 9> d_ie = Eigen::Matrix<double, 3, 9>::Zero();
  d_ie(1, 6) = -w * sL;
  d_ie(2, 6) = w * cL;
  Eigen::Matrix<double, 3, 9> d_en = Eigen::Matrix<double, 3, 9>::Zero();
  d_en(0, 4) = -1 / rm;
  d_en(0, 8) = VN / (rm * rm);
  d_en(1, 3) = 1 / rn;
  d_en(1, 8) = -VE / (rn * rn);
  d_en(2, 3) = tL / rn;
  d_en(2, 6) = VE / (rn * cL * cL);
  d_en(2, 8) = -VE * tL / (rn * rn);
  Matrix9d F = Matrix9d::Zero();
  F.block<3, 3>(0, 0) = -skew(w_ie + w_en);
  F.block<3, 9>(0, 0) += d_ie + d_en;
  F.block<3, 3>(3, 0) = skew(c.c_bn * c.f_b);
  F.block<3, 3>(3, 3) = -skew(2 * w_ie + w_en);
  F.block<3, 9>(3, 0) += skew(c.vel_enu) * (2 * d_ie + d_en);
  F(6, 4) = 1 / rm;
  F(6, 8) = -VN / (rm * rm);
  F(7, 3) = 1 / (rn * cL);
  F(7, 6) = VE * tL / (rn * cL);
  F(7, 8) = -VE / (rn * rn * cL);
  F(8, 5) = 1;
  return F;
}

}  // namespace

TEST_CASE("error model: analytic Jacobian matches central differences", "[error_model]") {
  const ErrorModelContext c = flyingContext();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  const Vector9d s = stateScale();
  for (int trial = 0; trial < 6; ++trial) {
    Vector9d x = Vector9d::Zero();
    if (trial > 0) {
      for (int j = 0; j < 9; ++j) x(j) = 50.0 * s(j) * n01(rng);  // large errors: nonlinear regime
    }
    requireJacobianClose(errorJacobian(x, c), numericJacobian(x, c));
  }
}

TEST_CASE("error model: linearization at zero is the paper's eq. (3)-(4)", "[error_model]") {
  ErrorModelContext c = flyingContext();
  c.gravity_error = false;
  const Matrix9d F = errorJacobian(Vector9d::Zero(), c);
  const Matrix9d P = paperJacobian(c);
  const Vector9d s = stateScale();
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) CHECK(std::abs(F(i, j) - P(i, j)) * s(j) <= 1e-12 * (1 + std::abs(P(i, j)) * s(j)));
  // The gravity error adds the vertical-channel feedback +2g/R dh only.
  c.gravity_error = true;
  const Matrix9d Fg = errorJacobian(Vector9d::Zero(), c);
  Matrix9d dF = Fg - F;
  CHECK(dF(5, 8) == Approx(-normalGravityHeightDerivative(c.llh.x(), c.llh.z())).epsilon(1e-12));
  CHECK(dF(5, 8) == Approx(2 * 9.79 / 6.37e6).epsilon(0.01));
  dF(5, 8) = 0.0;
  CHECK(dF.norm() == 0.0);
}

TEST_CASE("error model: the input term B u is the calibration residual", "[error_model]") {
  const ErrorModelContext c = flyingContext();
  const Vector9d f0 = errorDynamics(Vector9d::Zero(), c);
  const SensorErrorResidual& r = c.residual;
  CHECK((f0.head<3>() + c.c_bn * (r.gyro_matrix * c.w_ib_b + r.gyro_bias)).norm() < 1e-18);
  CHECK((f0.segment<3>(3) - c.c_bn * (r.accel_matrix * c.f_b + r.accel_bias)).norm() < 1e-15);
  CHECK(f0.tail<3>().norm() == 0.0);
  ErrorModelContext clean = c;
  clean.residual = SensorErrorResidual{};
  CHECK(errorDynamics(Vector9d::Zero(), clean).norm() == 0.0);
}

TEST_CASE("error model: Heun step and its transition matrix", "[error_model]") {
  ErrorModelContext c0 = flyingContext();
  ErrorModelContext c1 = c0;
  c1.llh.z() += 0.03;
  c1.c_bn = c0.c_bn * dcmFromEuler({1e-3, -2e-3, 1e-3});
  const double dt = 0.01;
  const Vector9d s = stateScale();
  Vector9d x;
  x << 2e-3, -1e-3, 5e-3, 0.3, -0.2, 0.1, 2e-6, -3e-6, 4.0;
  // Heun reproduces a fine RK4 integration of the same context to O(dt^3).
  Vector9d rk = x;
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    const double h = dt / n;
    const Vector9d k1 = errorDynamics(rk, c0), k2 = errorDynamics(rk + 0.5 * h * k1, c0),
                   k3 = errorDynamics(rk + 0.5 * h * k2, c0), k4 = errorDynamics(rk + h * k3, c0);
    rk += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Vector9d heun = errorPropagateHeun(x, c0, dt);
  for (int j = 0; j < 9; ++j) CHECK(std::abs(heun(j) - rk(j)) < 1e-9 * s(j));
  CHECK((heun - x).cwiseQuotient(s).norm() > 1e-6);  // the step does move the state

  // Phi is the exact derivative of the Heun map (central differences).
  const Matrix9d phi = errorTransition(x, c0, c1, dt);
  for (int j = 0; j < 9; ++j) {
    const double h = 1e-2 * s(j);
    Vector9d xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    const Vector9d col = (errorPropagateHeun(xp, c0, c1, dt) - errorPropagateHeun(xm, c0, c1, dt)) / (2 * h);
    for (int i = 0; i < 9; ++i) CHECK(std::abs(col(i) - phi(i, j)) * s(j) < 1e-10 * s(i));
  }
  // Without residual inputs X = 0 is an equilibrium and, for one context,
  // Phi = I + F dt + F^2 dt^2 / 2.
  ErrorModelContext clean = c0;
  clean.residual = SensorErrorResidual{};
  const Matrix9d F = errorJacobian(Vector9d::Zero(), clean);
  const Matrix9d expected = Matrix9d::Identity() + F * dt + F * F * dt * dt / 2;
  CHECK((errorTransition(clean, dt) - expected).norm() < 1e-15);
}

TEST_CASE("error model: 6-state reduction of eqs. (24)-(25)", "[error_model]") {
  const ErrorModelContext c = flyingContext();
  Vector6d x6;
  x6 << 0.3, -0.2, 0.1, 2e-6, -3e-6, 4.0;
  Vector9d x9 = Vector9d::Zero();
  x9.tail<6>() = x6;
  CHECK((errorDynamics6(x6, c) - errorDynamics(x9, c).tail<6>()).norm() < 1e-18);
  CHECK((errorJacobian6(x6, c) - errorJacobian(x9, c).block<6, 6>(3, 3)).norm() == 0.0);
  // In the 9-state Heun step the attitude error grows from 0 in the predictor
  // and feeds -phi x f^n into the velocity: the two steps differ by exactly
  // -dt^2/2 phi_dot x f^n there, and by O(dt^3) in position.
  const double dt = 0.01;
  const Vector6d step = errorPropagateHeun6(x6, c, c, dt);
  const Vector9d step9 = errorPropagateHeun(x9, c, dt);
  const Vector3d phi_dot = errorDynamics(x9, c).head<3>();
  const Vector3d predicted = -0.5 * dt * dt * phi_dot.cross(c.c_bn * c.f_b);
  CHECK(predicted.norm() > 1e-8);
  CHECK((step9.segment<3>(3) - step.head<3>() - predicted).norm() < 1e-3 * predicted.norm());
  CHECK(std::abs(step9(8) - step(5)) < 1e-9);
  const Matrix6d phi6 = errorTransition6(x6, c, c, 0.01);
  const Matrix6d F6 = errorJacobian6(x6, c);
  CHECK((phi6 - Matrix6d::Identity() - 0.01 * F6).norm() < 1e-6);
}

TEST_CASE("error model: measurement matrices of eqs. (7) and (26)", "[error_model]") {
  const double lat = 31 * kDeg;
  const Matrix9d H = measurementMatrixLocal(lat);
  CHECK(H.diagonal().head<6>() == Vector6d::Ones());
  CHECK(H(6, 6) == meridianRadius(lat));
  CHECK(H(7, 7) == Approx(normalRadius(lat) * std::cos(lat)));
  CHECK(H(8, 8) == 1.0);
  CHECK((H - Matrix9d(H.diagonal().asDiagonal())).norm() == 0.0);
  const Matrix6d Hg = measurementMatrixGlobal(lat, 100.0);
  CHECK(Hg(3, 3) == meridianRadius(lat) + 100.0);
  CHECK(Hg(4, 4) == Approx((normalRadius(lat) + 100.0) * std::cos(lat)));
  // dL of 1 m north maps to 1 m.
  Vector9d x = Vector9d::Zero();
  x(6) = 1.0 / meridianRadius(lat);
  CHECK((H * x)(6) == Approx(1.0));
}
