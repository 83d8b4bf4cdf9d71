#include "imanav/nav/error_model.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "error_dynamics_kernel.hpp"

// Linearized at X = 0, errorDynamics() gives eq. (3) with eq. (4) except for
// three evident typos of the printed equations, corrected here:
//  1. delta omega_en^n, first row: the paper prints "+ dh dV_N/(R_M+h)^2"; the
//     derivative of -V_N/(R_M+h) w.r.t. h is "+ dh V_N/(R_M+h)^2".
//  2. delta omega_ie^n: the paper prints [0, dL w_ie sin L, dL w_ie cos L]; the
//     derivative of w_ie cos L is -w_ie sin L, so the north term is negative.
//  3. d(dlambda)/dt: the paper prints "- dh V_E/(R_N+h)"; the derivative of
//     V_E sec L/(R_N+h) w.r.t. h is "- dh V_E sec L/(R_N+h)^2".

namespace imanav::nav {
namespace {

using TrueState = kernel::TrueState<double>;
using NominalState = ErrorModelNominal;

NominalState computeNominal(const ErrorModelContext& c) {
  NominalState n;
  const EarthTerms e(c.llh);
  n.rm0 = e.meridian;
  n.rn0 = e.normal;
  n.rm = e.rm;
  n.rn = e.rn;
  n.sin_lat = e.sin_lat;
  n.cos_lat = e.cos_lat;
  {
    const NormalGravityProfile g(NormalGravityProfile::OfSine{}, e.sin_lat);
    const double a2 = wgs84::kA * wgs84::kA;
    n.gravity_dh1 = g.g0 * (g.k_height - 6.0 * c.llh.z() / a2);
    n.gravity_dh2 = 3.0 * g.g0 / a2;
  }
  n.w_ie = e.earthRate();
  n.w_en = e.transportRate(c.vel_enu);
  n.f_n = c.c_bn * c.f_b;
  n.w_in = n.w_ie + n.w_en;
  n.coriolis = (2.0 * n.w_ie + n.w_en).cross(c.vel_enu);
  const SensorErrorResidual& r = c.residual;
  n.gyro_residual_n = c.c_bn * (r.gyro_matrix * c.w_ib_b + r.gyro_bias);
  n.accel_residual_n = c.c_bn * (r.accel_matrix * c.f_b + r.accel_bias);
  n.lat_rate = c.vel_enu.y() / n.rm;
  n.lon_rate = c.vel_enu.x() / (n.rn * n.cos_lat);
  n.valid = true;
  return n;
}

// The prepared nominal terms, or computed into scratch if not prepared.
const NominalState& nominalState(const ErrorModelContext& c, NominalState& scratch) {
  if (c.nominal.valid) return c.nominal;
  scratch = computeNominal(c);
  return scratch;
}

// d(omega_ie + omega_en)_true / d[dV (3), dL, dh] as a 3x5 block, and the
// same for 2 omega_ie + omega_en.
struct RateDerivatives {
  Eigen::Matrix<double, 3, 5> w_in;
  Eigen::Matrix<double, 3, 5> omega;
};

RateDerivatives rateDerivatives(const TrueState& t) {
  const double sl = t.sin_lat, cl = t.cos_lat, tl = t.tan_lat;
  const double we = wgs84::kOmegaIe;
  Eigen::Matrix<double, 3, 5> d_ie = Eigen::Matrix<double, 3, 5>::Zero();
  d_ie(1, 3) = we * sl;  // d/d(dL) of w cos(L - dL)
  d_ie(2, 3) = -we * cl;
  Eigen::Matrix<double, 3, 5> d_en = Eigen::Matrix<double, 3, 5>::Zero();
  d_en(0, 1) = 1.0 / t.rm;
  d_en(1, 0) = -1.0 / t.rn;
  d_en(2, 0) = -tl / t.rn;
  d_en(2, 3) = -t.vel0 / (t.rn * cl * cl);
  d_en(0, 4) = -t.vel1 / (t.rm * t.rm);
  d_en(1, 4) = t.vel0 / (t.rn * t.rn);
  d_en(2, 4) = t.vel0 * tl / (t.rn * t.rn);
  return {d_ie + d_en, 2.0 * d_ie + d_en};
}

}  // namespace

void prepareErrorContext(ErrorModelContext& ctx) {
  ctx.nominal = computeNominal(ctx);
}

Vector9d errorDynamics(const Vector9d& x, const ErrorModelContext& c) {
  NominalState scratch;
  Vector9d out;
  kernel::errorDynamicsLanes<double, true>(x.data(), c, nominalState(c, scratch), out.data());
  return out;
}

Matrix9d errorJacobian(const Vector9d& x, const ErrorModelContext& c) {
  NominalState scratch;
  const NominalState& n = nominalState(c, scratch);
  const TrueState t = kernel::trueState(x(3), x(4), x(5), x(6), x(8), c, n);
  const Eigen::Vector3d vel(t.vel0, t.vel1, t.vel2);
  const RateDerivatives d = rateDerivatives(t);
  // Columns of the 3x5 blocks: dV_E dV_N dV_U dL dh -> state indices 3 4 5 6 8.
  constexpr int kCols[5] = {3, 4, 5, 6, 8};
  Matrix9d F = Matrix9d::Zero();
  F.block<3, 3>(0, 0) = -skew(n.w_ie + n.w_en);
  F.block<3, 3>(3, 0) = skew(n.f_n);
  // Coriolis term Omega_t x V_t = -V_t x Omega_t.
  const Eigen::Vector3d omega_true = 2.0 * Eigen::Vector3d(0.0, t.w_ie1, t.w_ie2) +
                                     Eigen::Vector3d(t.w_en0, t.w_en1, t.w_en2);
  const Eigen::Matrix<double, 3, 5> coriolis = -skew(vel) * d.omega;
  for (int k = 0; k < 5; ++k) {
    F.block<3, 1>(0, kCols[k]) = -d.w_in.col(k);
    F.block<3, 1>(3, kCols[k]) = coriolis.col(k);
  }
  F.block<3, 3>(3, 3) += -skew(omega_true);  // d(Omega_t x (V - dV))/d dV, direct part
  if (c.gravity_error) F(5, 8) += -normalGravityHeightDerivative(c.llh.x(), c.llh.z() - x(8));
  // Position rows.
  const double cl = t.cos_lat, tl = t.tan_lat;
  F(6, 4) = 1.0 / t.rm;
  F(6, 8) = -t.vel1 / (t.rm * t.rm);
  F(7, 3) = 1.0 / (t.rn * cl);
  F(7, 6) = t.vel0 * tl / (t.rn * cl);
  F(7, 8) = -t.vel0 / (t.rn * t.rn * cl);
  F(8, 5) = 1.0;
  return F;
}

Vector9d errorPropagateHeun(const Vector9d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                            double dt) {
  NominalState scratch0, scratch1;
  Vector9d out;
  kernel::errorHeunLanes<double, true>(x.data(), ctx0, nominalState(ctx0, scratch0), ctx1,
                                       nominalState(ctx1, scratch1), dt, out.data());
  return out;
}

Matrix9d errorTransition(const Vector9d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                         double dt) {
  const Matrix9d f0 = errorJacobian(x, ctx0);
  const Matrix9d f1 = errorJacobian(x + dt * errorDynamics(x, ctx0), ctx1);
  return Matrix9d::Identity() + 0.5 * dt * (f0 + f1 + dt * f1 * f0);
}

Vector6d errorDynamics6(const Vector6d& x, const ErrorModelContext& c) {
  NominalState scratch;
  Vector6d out;
  kernel::errorDynamicsLanes<double, false>(x.data(), c, nominalState(c, scratch), out.data());
  return out;
}

Matrix6d errorJacobian6(const Vector6d& x, const ErrorModelContext& c) {
  Vector9d x9 = Vector9d::Zero();
  x9.tail<6>() = x;
  return errorJacobian(x9, c).block<6, 6>(3, 3);
}

Vector6d errorPropagateHeun6(const Vector6d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                             double dt) {
  NominalState scratch0, scratch1;
  Vector6d out;
  kernel::errorHeunLanes<double, false>(x.data(), ctx0, nominalState(ctx0, scratch0), ctx1,
                                        nominalState(ctx1, scratch1), dt, out.data());
  return out;
}

namespace {

// Eq. (6) for the columns of X (kDim x count, column-major) four at a time,
// one per lane of a Quad, then two in a Pair, then a last one alone.
template <int kDim>
void heunPoints(const double* X, Eigen::Index count, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                const SensorStateModel& m, double dt, double* Y) {
  NominalState scratch0, scratch1;
  const NominalState& n0 = nominalState(ctx0, scratch0);
  const NominalState& n1 = nominalState(ctx1, scratch1);
  // Points k .. k + lanes - 1 in the lanes of V (column j of X in lane j).
  auto lanes = [&](auto lane_type, Eigen::Index k) {
    using V = decltype(lane_type);
    constexpr int kL = kernel::kLanes<V>;
    V x[kDim], y[kDim];
    for (int i = 0; i < kDim; ++i) {
      double in[kL];
      for (int j = 0; j < kL; ++j) in[j] = X[(k + j) * kDim + i];
      std::memcpy(&x[i], in, sizeof(V));
    }
    kernel::heunLanes<V, kDim>(x, ctx0, n0, ctx1, n1, m, dt, y);
    for (int i = 0; i < kDim; ++i)
      for (int j = 0; j < kL; ++j) Y[(k + j) * kDim + i] = y[i][j];
  };
  Eigen::Index k = 0;
  for (; k + 3 < count; k += 4) lanes(kernel::Quad{}, k);
  if (k + 1 < count) {
    lanes(kernel::Pair{}, k);
    k += 2;
  }
  if (k < count) kernel::heunLanes<double, kDim>(X + k * kDim, ctx0, n0, ctx1, n1, m, dt, Y + k * kDim);
}

}  // namespace

void errorPropagateHeunPoints(const double* X, Eigen::Index count, const ErrorModelContext& ctx0,
                              const ErrorModelContext& ctx1, double dt, double* Y) {
  heunPoints<9>(X, count, ctx0, ctx1, SensorStateModel{}, dt, Y);
}

void errorPropagateHeun6Points(const double* X, Eigen::Index count, const ErrorModelContext& ctx0,
                               const ErrorModelContext& ctx1, double dt, double* Y) {
  heunPoints<6>(X, count, ctx0, ctx1, SensorStateModel{}, dt, Y);
}

Matrix6d errorTransition6(const Vector6d& x, const ErrorModelContext& ctx0, const ErrorModelContext& ctx1,
                          double dt) {
  const Matrix6d f0 = errorJacobian6(x, ctx0);
  const Matrix6d f1 = errorJacobian6(x + dt * errorDynamics6(x, ctx0), ctx1);
  return Matrix6d::Identity() + 0.5 * dt * (f0 + f1 + dt * f1 * f0);
}

namespace {

void checkSensorDim(Eigen::Index n) {
  if (n != 15 && n != 21) throw std::invalid_argument("sensor error model: 15 or 21 states");
}

}  // namespace

ErrorStateVector sensorErrorDynamics(const ErrorStateVector& x, const ErrorModelContext& c,
                                     const SensorStateModel& m) {
  checkSensorDim(x.size());
  NominalState scratch;
  const NominalState& n = nominalState(c, scratch);
  ErrorStateVector out(x.size());
  if (x.size() == 15) {
    kernel::dynamicsLanes<double, 15>(x.data(), c, n, m, out.data());
  } else {
    kernel::dynamicsLanes<double, 21>(x.data(), c, n, m, out.data());
  }
  return out;
}

ErrorStateMatrix sensorErrorJacobian(const ErrorStateVector& x, const ErrorModelContext& c,
                                     const SensorStateModel& m) {
  checkSensorDim(x.size());
  const Eigen::Index dim = x.size();
  ErrorStateMatrix F = ErrorStateMatrix::Zero(dim, dim);
  F.topLeftCorner<9, 9>() = errorJacobian(x.head<9>(), c);
  const Eigen::Matrix3d& C = c.c_bn;
  F.block<3, 3>(0, 9) = -C;   // attitude rate: -C_b^n dw
  F.block<3, 3>(3, 12) = C;   // velocity rate: +C_b^n df
  F.block<3, 3>(9, 9).diagonal().setConstant(-m.gyro_bias_rate);
  F.block<3, 3>(12, 12).diagonal().setConstant(-m.accel_bias_rate);
  if (dim == 21) {
    F.block<3, 3>(0, 15) = -C * c.w_ib_b.asDiagonal();
    F.block<3, 3>(3, 18) = C * c.f_b.asDiagonal();
    F.block<3, 3>(15, 15).diagonal().setConstant(-m.gyro_scale_rate);
    F.block<3, 3>(18, 18).diagonal().setConstant(-m.accel_scale_rate);
  }
  return F;
}

ErrorStateVector sensorErrorPropagateHeun(const ErrorStateVector& x, const ErrorModelContext& ctx0,
                                          const ErrorModelContext& ctx1, const SensorStateModel& m, double dt) {
  checkSensorDim(x.size());
  ErrorStateVector out(x.size());
  sensorErrorPropagateHeunPoints(x.data(), static_cast<int>(x.size()), 1, ctx0, ctx1, m, dt, out.data());
  return out;
}

ErrorStateMatrix sensorErrorTransition(const ErrorStateVector& x, const ErrorModelContext& ctx0,
                                       const ErrorModelContext& ctx1, const SensorStateModel& m, double dt) {
  const ErrorStateMatrix f0 = sensorErrorJacobian(x, ctx0, m);
  const ErrorStateVector x1 = x + dt * sensorErrorDynamics(x, ctx0, m);
  const ErrorStateMatrix f1 = sensorErrorJacobian(x1, ctx1, m);
  ErrorStateMatrix phi = ErrorStateMatrix::Identity(x.size(), x.size());
  phi += 0.5 * dt * (f0 + f1 + dt * f1 * f0);
  return phi;
}

void sensorErrorPropagateHeunPoints(const double* X, int dim, Eigen::Index count, const ErrorModelContext& ctx0,
                                    const ErrorModelContext& ctx1, const SensorStateModel& m, double dt,
                                    double* Y) {
  checkSensorDim(dim);
  if (dim == 15) {
    heunPoints<15>(X, count, ctx0, ctx1, m, dt, Y);
  } else {
    heunPoints<21>(X, count, ctx0, ctx1, m, dt, Y);
  }
}

Vector9d measurementDiagonalLocal(double lat, double height) {
  const EarthTerms earth(Eigen::Vector3d(lat, 0.0, height));
  Vector9d d = Vector9d::Ones();
  d(6) = earth.rm;
  d(7) = earth.rn * earth.cos_lat;
  return d;
}

Matrix9d measurementMatrixLocal(double lat, double height) { return measurementDiagonalLocal(lat, height).asDiagonal(); }

Matrix6d measurementMatrixGlobal(double lat, double height) {
  Vector6d d = Vector6d::Ones();
  d(3) = meridianRadius(lat) + height;
  d(4) = (normalRadius(lat) + height) * std::cos(lat);
  return d.asDiagonal();
}

}  // namespace imanav::nav
