#pragma once
// Error-state model of one local filter, eqs. (2)-(4), and its 6-state
// reduction without attitude, eqs. (24)-(25).
//
// State (eq. 2): X = [phi_E phi_N phi_U, dV_E dV_N dV_U, dL dlambda dh] with
// every error defined as computed minus true (dV = V_est - V, dL = L_est - L)
// and phi the misalignment C_b^n,est = exp(-[phi x]) C_b^n (attitude.hpp).
//
// errorDynamics() is the continuous nonlinear form f~(X) + B u of eq. (5): the
// position/velocity-dependent terms of eq. (3) are evaluated as exact
// differences between the nominal (computed) state and the true state implied
// by X (nominal minus X), while the attitude terms are the first-order ones of
// eq. (3). Its linearization at X = 0 is eq. (3) with eq. (4) after fixing the
// paper's typos (see error_model.cpp). Conventions:
//  - the radii R_M, R_N are frozen at the nominal latitude (their latitude
//    derivative is O(e^2) and is neglected in eq. (3) as well);
//  - gravity error dg = g(L,h) - g(L,h-dh) is included when
//    ErrorModelContext::gravity_error is true (not in eq. 3; it is the vertical
//    channel's positive feedback, ~2g/R dh);
//  - the calibration residuals (B u in eq. 5) enter as C_b^n(M_G w + eps) and
//    C_b^n(M_A f + nabla), with M = [dK] + [dA] (first order of eq. 1).
#include <Eigen/Core>

namespace imanav::nav {

using Vector9d = Eigen::Matrix<double, 9, 1>;
using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Residual (uncompensated) deterministic sensor errors, body frame.
struct SensorErrorResidual {
  Eigen::Matrix3d accel_matrix = Eigen::Matrix3d::Zero();  // [dK_A] + [dA]
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();    // nabla [m/s^2]
  Eigen::Matrix3d gyro_matrix = Eigen::Matrix3d::Zero();   // [dK_G] + [dG]
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();     // epsilon [rad/s]
};

// Nominal trajectory and inputs the error dynamics are linearized about.
// Quantities of the nominal state that every evaluation of the model about
// one context shares (radii, rates, gravity, f^n). prepareErrorContext()
// computes them once; without it each evaluation does (same values).
struct ErrorModelNominal {
  bool valid = false;
  double rm0 = 0, rn0 = 0;  // R_M(L), R_N(L)
  double rm = 0, rn = 0;    // R_M(L) + h, R_N(L) + h
  double sin_lat = 0, cos_lat = 1;
  double gravity_dh1 = 0, gravity_dh2 = 0;  // normal gravity g(h - dh) - g(h) = dh (dh1 + dh dh2)
  Eigen::Vector3d w_ie = Eigen::Vector3d::Zero(), w_en = Eigen::Vector3d::Zero(), f_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_in = Eigen::Vector3d::Zero();      // w_ie + w_en
  Eigen::Vector3d coriolis = Eigen::Vector3d::Zero();  // (2 w_ie + w_en) x V
  Eigen::Vector3d gyro_residual_n = Eigen::Vector3d::Zero();   // C_b^n (([dK_G]+[dG]) w + eps)
  Eigen::Vector3d accel_residual_n = Eigen::Vector3d::Zero();  // C_b^n (([dK_A]+[dA]) f + nabla)
  double lat_rate = 0, lon_rate = 0;  // V_N / (R_M+h), V_E / ((R_N+h) cos L)
};

struct ErrorModelContext {
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();      // nominal L, lambda, h
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();  // nominal V^n
  Eigen::Matrix3d c_bn = Eigen::Matrix3d::Identity(); // nominal C_b^n
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();      // specific force [m/s^2]
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();   // angular rate [rad/s]
  SensorErrorResidual residual;
  bool gravity_error = true;
  ErrorModelNominal nominal;  // prepared by prepareErrorContext(); call it after the last change above
};

// Fills ctx.nominal (the filters evaluate the model about one context 2n+1
// times per step: eq. 10's sigma points).
void prepareErrorContext(ErrorModelContext& ctx);

// dX/dt = f(X; context), eq. (3)/(5).
Vector9d errorDynamics(const Vector9d& x, const ErrorModelContext& ctx);

// Analytic Jacobian dF = d f / d X at x.
Matrix9d errorJacobian(const Vector9d& x, const ErrorModelContext& ctx);

// Improved Euler (Heun) step of eq. (6) over dt, with the context at the start
// (ctx0) and at the end (ctx1) of the interval.
Vector9d errorPropagateHeun(const Vector9d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                            double dt);
inline Vector9d errorPropagateHeun(const Vector9d& x, const ErrorModelContext& ctx, double dt) {
  return errorPropagateHeun(x, ctx, ctx, dt);
}

// Transition matrix Phi = d X(k) / d X(k-1) of the Heun step at x (for a
// linear model: I + F dt + F^2 dt^2 / 2).
Matrix9d errorTransition(const Vector9d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1, double dt);
inline Matrix9d errorTransition(const ErrorModelContext& ctx, double dt) {
  return errorTransition(Vector9d::Zero(), ctx, ctx, dt);
}

// 6-state reduction, eqs. (24)-(25): X' = [dV_E dV_N dV_U dL dlambda dh], i.e.
// eq. (3) with the attitude error removed (phi = 0).
Vector6d errorDynamics6(const Vector6d& x, const ErrorModelContext& ctx);
Matrix6d errorJacobian6(const Vector6d& x, const ErrorModelContext& ctx);
Vector6d errorPropagateHeun6(const Vector6d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                             double dt);
Matrix6d errorTransition6(const Vector6d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                          double dt);

// The Heun steps above for many error states at once (a filter's sigma
// points): X and Y are column-major, one state per column (9 or 6 rows,
// count columns; Y may not alias X). Bit for bit the per-state results;
// four (or two) states share the arithmetic, one per vector lane.
void errorPropagateHeunPoints(const double* X, Eigen::Index count, const ErrorModelContext& ctx0,
                              const ErrorModelContext& ctx1, double dt, double* Y);
void errorPropagateHeun6Points(const double* X, Eigen::Index count, const ErrorModelContext& ctx0,
                               const ErrorModelContext& ctx1, double dt, double* Y);

// Sensor error states appended to the 9 of eq. (2) (not in the paper, which
// assumes an exact calibration; docs/fusion.md "Sensor error states"):
//   X[9..11]  gyro bias residual [rad/s]     X[12..14] accelerometer bias residual [m/s^2]
//   X[15..17] gyro scale residual [1]        X[18..20] accelerometer scale residual [1]
// (15 states: the biases; 21: biases and scale factors, KF-GINS' state).
// A residual is the error left in the compensated sample (compensated minus
// true: dw = b_g + diag(w) s_g); each is a first-order Gauss-Markov process
// dx/dt = -x / tau + w, rate = 1 / tau (0: a random constant or walk).
struct SensorStateModel {
  double gyro_bias_rate = 0.0, accel_bias_rate = 0.0;    // 1/s
  double gyro_scale_rate = 0.0, accel_scale_rate = 0.0;  // 1/s
};

inline constexpr int kMaxErrorStates = 21;
using ErrorStateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxErrorStates, 1>;
using ErrorStateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxErrorStates, kMaxErrorStates>;

// dX/dt of the 15- or 21-state model (x.size()): eq. (3) with the sensor
// residuals of X in place of SensorErrorResidual's (both are added).
ErrorStateVector sensorErrorDynamics(const ErrorStateVector& x, const ErrorModelContext& ctx,
                                     const SensorStateModel& model);
// Its analytic Jacobian at x.
ErrorStateMatrix sensorErrorJacobian(const ErrorStateVector& x, const ErrorModelContext& ctx,
                                     const SensorStateModel& model);
// Heun step (eq. 6) of the 15- or 21-state model.
ErrorStateVector sensorErrorPropagateHeun(const ErrorStateVector& x, const ErrorModelContext& ctx0,
                                          const ErrorModelContext& ctx1, const SensorStateModel& model, double dt);
// Its transition matrix at x.
ErrorStateMatrix sensorErrorTransition(const ErrorStateVector& x, const ErrorModelContext& ctx0,
                                       const ErrorModelContext& ctx1, const SensorStateModel& model, double dt);
// The Heun step for count states of dim (15 or 21) rows, as errorPropagateHeunPoints.
void sensorErrorPropagateHeunPoints(const double* X, int dim, Eigen::Index count, const ErrorModelContext& ctx0,
                                    const ErrorModelContext& ctx1, const SensorStateModel& model, double dt,
                                    double* Y);

// Measurement matrix of eq. (7): diag(1,1,1,1,1,1, R_M, R_N cos L, 1). The
// paper writes R_M, R_N; the exact metric is R_M + h, R_N + h, used when a
// height is given (height = 0 reproduces the paper's matrix).
Matrix9d measurementMatrixLocal(double lat, double height = 0.0);
// Its diagonal.
Vector9d measurementDiagonalLocal(double lat, double height = 0.0);

// Measurement matrix of eq. (26): diag(1,1,1, R_M, R_N cos L, 1).
Matrix6d measurementMatrixGlobal(double lat, double height = 0.0);

}  // namespace imanav::nav
