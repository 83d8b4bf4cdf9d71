// The sensor error states appended to eq. (2) (nav/error_model.hpp): gyro and
// accelerometer biases (15 states) and scale factors (21), first-order
// Gauss-Markov. Their Jacobian against central differences, the sigma-point
// lanes against the one-state step, and their physics: a bias state acts
// exactly as the calibration residual SensorErrorResidual does in eq. (3).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/error_model.hpp"

using namespace imanav::nav;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ErrorModelContext drivingContext() {
  ErrorModelContext c;
  c.llh = Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  c.vel_enu = Vector3d(11.0, -7.0, 0.2);
  c.c_bn = dcmFromEuler({-60 * kDeg, 1.5 * kDeg, -2 * kDeg});
  c.f_b = Vector3d(0.3, 1.1, 9.9);
  c.w_ib_b = Vector3d(0.01, -0.02, 0.3);
  prepareErrorContext(c);
  return c;
}

SensorStateModel markov() {
  SensorStateModel m;
  m.gyro_bias_rate = 1.0 / 1800.0;
  m.accel_bias_rate = 1.0 / 900.0;
  m.gyro_scale_rate = 1.0 / 3600.0;
  m.accel_scale_rate = 1.0 / 7200.0;
  return m;
}

// Typical magnitudes per state (difference steps and comparison scale).
ErrorStateVector stateScale(int n) {
  ErrorStateVector s(n);
  s.head<9>() << 1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0, 1e-5, 1e-5, 10.0;
  s.segment<3>(9).setConstant(1e-4);   // rad/s (20 deg/h)
  s.segment<3>(12).setConstant(1e-2);  // m/s^2 (1 mg)
  if (n == 21) s.tail<6>().setConstant(1e-3);
  return s;
}

ErrorStateVector someState(int n) {
  ErrorStateVector x = stateScale(n);
  for (int i = 0; i < n; ++i) x(i) *= 0.3 * std::sin(1.7 * i + 0.4);
  return x;
}

}  // namespace

TEST_CASE("sensor error model: analytic Jacobian matches central differences", "[error_model]") {
  const ErrorModelContext c = drivingContext();
  for (int n : {15, 21}) {
    const ErrorStateVector x = someState(n), s = stateScale(n);
    const ErrorStateMatrix F = sensorErrorJacobian(x, c, markov());
    for (int j = 0; j < n; ++j) {
      const double h = 1e-2 * s(j);
      ErrorStateVector xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const ErrorStateVector col = (sensorErrorDynamics(xp, c, markov()) - sensorErrorDynamics(xm, c, markov())) / (2 * h);
      for (int i = 0; i < n; ++i) {
        double row = 0.0;
        for (int k = 0; k < n; ++k) row = std::max(row, std::abs(F(i, k)) * s(k));
        INFO(n << " states: F(" << i << "," << j << ") analytic " << F(i, j) << " numeric " << col(i));
        CHECK(std::abs(F(i, j) - col(i)) * s(j) <= 1e-8 * row + 1e-300);
      }
    }
  }
}

TEST_CASE("sensor error model: a bias state acts as the calibration residual of eq. (3)", "[error_model]") {
  ErrorModelContext with_residual = drivingContext();
  const ErrorModelContext plain = drivingContext();
  const Vector3d gyro_bias(2e-4, -1e-4, 5e-5), accel_bias(0.02, -0.01, 0.05);
  const Vector3d gyro_scale(1e-3, -2e-3, 5e-4), accel_scale(-1e-3, 2e-3, 1e-3);
  with_residual.residual.gyro_bias = gyro_bias;
  with_residual.residual.accel_bias = accel_bias;
  with_residual.residual.gyro_matrix = gyro_scale.asDiagonal();
  with_residual.residual.accel_matrix = accel_scale.asDiagonal();
  prepareErrorContext(with_residual);
  ErrorStateVector x = ErrorStateVector::Zero(21);
  x.head<9>() = someState(9);
  x.segment<3>(9) = gyro_bias;
  x.segment<3>(12) = accel_bias;
  x.segment<3>(15) = gyro_scale;
  x.segment<3>(18) = accel_scale;
  const ErrorStateVector f = sensorErrorDynamics(x, plain, SensorStateModel{});
  const Vector9d f9 = errorDynamics(Vector9d(x.head<9>()), with_residual);
  CHECK((f.head<9>() - f9).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(f.tail<12>().isZero());  // random constants (rate 0)
  // Gauss-Markov decay.
  const ErrorStateVector g = sensorErrorDynamics(x, plain, markov());
  CHECK(g(9) == Approx(-gyro_bias.x() / 1800.0));
  CHECK(g(14) == Approx(-accel_bias.z() / 900.0));
  CHECK(g(15) == Approx(-gyro_scale.x() / 3600.0));
  CHECK(g(20) == Approx(-accel_scale.z() / 7200.0));
  // 15 states: the same rows without the scale factors.
  ErrorStateVector x15 = x.head<15>();
  ErrorModelContext bias_only = with_residual;
  bias_only.residual.gyro_matrix.setZero();
  bias_only.residual.accel_matrix.setZero();
  prepareErrorContext(bias_only);
  CHECK((sensorErrorDynamics(x15, plain, markov()).head<9>() - errorDynamics(Vector9d(x.head<9>()), bias_only))
            .cwiseAbs()
            .maxCoeff() < 1e-15);
}

TEST_CASE("sensor error model: sigma-point lanes give the one-state step bit for bit", "[error_model]") {
  const ErrorModelContext c0 = drivingContext();
  ErrorModelContext c1 = drivingContext();
  c1.vel_enu += Vector3d(0.05, 0.02, 0.0);
  c1.w_ib_b.z() += 0.001;
  prepareErrorContext(c1);
  for (int n : {15, 21}) {
    constexpr int kPoints = 7;  // a Quad, a Pair and a single
    Eigen::MatrixXd X(n, kPoints), Y(n, kPoints);
    for (int k = 0; k < kPoints; ++k) X.col(k) = someState(n) * (1.0 + 0.25 * k) * (k % 2 ? -1.0 : 1.0);
    sensorErrorPropagateHeunPoints(X.data(), n, kPoints, c0, c1, markov(), 0.01, Y.data());
    for (int k = 0; k < kPoints; ++k) {
      const ErrorStateVector one = sensorErrorPropagateHeun(ErrorStateVector(X.col(k)), c0, c1, markov(), 0.01);
      for (int i = 0; i < n; ++i) CHECK(Y(i, k) == one(i));
    }
    // The transition matrix is the derivative of the step.
    const ErrorStateVector x = someState(n), s = stateScale(n);
    const ErrorStateMatrix phi = sensorErrorTransition(x, c0, c1, markov(), 0.01);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-2 * s(j);
      ErrorStateVector xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const ErrorStateVector col =
          (sensorErrorPropagateHeun(xp, c0, c1, markov(), 0.01) - sensorErrorPropagateHeun(xm, c0, c1, markov(), 0.01)) /
          (2 * h);
      for (int i = 0; i < n; ++i) {
        INFO(n << " states: Phi(" << i << "," << j << ")");
        CHECK(std::abs(phi(i, j) - col(i)) * s(j) <= 1e-8 * s(i) + 1e-12 * std::abs(col(i)) * s(j));
      }
    }
  }
}
