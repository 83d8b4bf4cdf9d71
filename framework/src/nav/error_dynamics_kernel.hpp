#pragma once
// The nonlinear error dynamics f(X) of eq. (3)/(5) and its Heun step (eq. 6)
// written once for a lane type T: double (one error state), Pair or Quad
// (two or four error states, one per vector lane). Every lane performs exactly the
// operations, in exactly the order, of the scalar evaluation (IEEE
// arithmetic, no reassociation, no FMA on the baseline x86-64 target), so
// a pair of points gives bit for bit the results of two single evaluations
// (tests/nav/test_error_model_points.cpp). The sigma-point filters evaluate
// the model 2(2n + 1) times per step; pairing halves the arithmetic.
#include <cmath>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/error_model.hpp"

namespace imanav::nav::kernel {

// Two doubles, one per SSE2 lane, and four, one per AVX lane (GCC/Clang
// vector extension: arithmetic is element-wise, a double operand is
// broadcast; without AVX a Quad is computed as two SSE2 halves, with the
// same results).
typedef double Pair __attribute__((vector_size(16)));
typedef double Quad __attribute__((vector_size(32)));
template <class V>
inline constexpr int kLanes = sizeof(V) / sizeof(double);

// sin and cos of L - dL from those of L by the angle-difference identity,
// with sin dL and cos dL by their Taylor series: exact to rounding for
// |dL| < 1e-3 rad (6 km), far beyond any sigma point of a navigation error.
template <class T>
inline void sinCosSeries(T dlat, const ErrorModelNominal& n, T& s, T& c) {
  constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k42 = 1.0 / 42.0, k12 = 1.0 / 12.0, k30 = 1.0 / 30.0;
  const T d2 = dlat * dlat;
  const T sin_d = dlat * (1.0 - d2 * k6 * (1.0 - d2 * k20 * (1.0 - d2 * k42)));
  const T cos_d = 1.0 - d2 * 0.5 * (1.0 - d2 * k12 * (1.0 - d2 * k30));
  s = n.sin_lat * cos_d - n.cos_lat * sin_d;
  c = n.cos_lat * cos_d + n.sin_lat * sin_d;
}

// Larger offsets use the library functions.
inline void sinCosOfDifference(double lat, double dlat, const ErrorModelNominal& n, double& s, double& c) {
  if (std::abs(dlat) < 1e-3) {
    sinCosSeries(dlat, n, s, c);
  } else {
    s = std::sin(lat - dlat);
    c = std::cos(lat - dlat);
  }
}

// For lane vectors (Pair, Quad): the series for all lanes if all are small
// enough, otherwise lane by lane as above.
template <class V>
inline void sinCosOfDifference(double lat, V dlat, const ErrorModelNominal& n, V& s, V& c) {
  bool small = true;
  for (int i = 0; i < kLanes<V>; ++i) small = small && std::abs(dlat[i]) < 1e-3;
  if (small) {
    sinCosSeries(dlat, n, s, c);
    return;
  }
  for (int i = 0; i < kLanes<V>; ++i) {
    double si, ci;
    sinCosOfDifference(lat, double{dlat[i]}, n, si, ci);
    s[i] = si;
    c[i] = ci;
  }
}

// Quantities of the true state implied by X (V - dV, L - dL, h - dh), with
// the radii frozen at the nominal latitude (the dynamics here and the
// Jacobian in error_model.cpp share them).
template <class T>
struct TrueState {
  T vel0, vel1, vel2;              // V - dV
  T rm, rn;                        // R_M(L) + h - dh, R_N(L) + h - dh
  T sin_lat, cos_lat;              // of L - dL
  T inv_rm, inv_rn, sec_lat, tan_lat;
  T w_ie1, w_ie2;                  // omega_ie^n at the true latitude (east = 0)
  T w_en0, w_en1, w_en2;           // omega_en^n of the true state
};

template <class T>
inline TrueState<T> trueState(T dv0, T dv1, T dv2, T dlat, T dh, const ErrorModelContext& c,
                              const ErrorModelNominal& n) {
  TrueState<T> t;
  t.vel0 = c.vel_enu.x() - dv0;
  t.vel1 = c.vel_enu.y() - dv1;
  t.vel2 = c.vel_enu.z() - dv2;
  const T h = c.llh.z() - dh;
  t.rm = n.rm0 + h;
  t.rn = n.rn0 + h;
  sinCosOfDifference(c.llh.x(), dlat, n, t.sin_lat, t.cos_lat);
  // Reciprocals once: this runs twice per sigma point and step (eq. 10).
  t.inv_rm = 1.0 / t.rm;
  t.inv_rn = 1.0 / t.rn;
  t.sec_lat = 1.0 / t.cos_lat;
  t.tan_lat = t.sin_lat * t.sec_lat;
  t.w_ie1 = wgs84::kOmegaIe * t.cos_lat;
  t.w_ie2 = wgs84::kOmegaIe * t.sin_lat;
  t.w_en0 = -t.vel1 * t.inv_rm;
  t.w_en1 = t.vel0 * t.inv_rn;
  t.w_en2 = t.vel0 * t.tan_lat * t.inv_rn;
  return t;
}

// f(X) for the 9-state model (kAttitude: X = [phi, dV, dL, dlambda, dh],
// eq. 2) or the 6-state one (X = [dV, dL, dlambda, dh], eq. 24, phi = 0).
template <class T, bool kAttitude>
inline void errorDynamicsLanes(const T* x, const ErrorModelContext& c, const ErrorModelNominal& n, T* out) {
  constexpr int o = kAttitude ? 3 : 0;  // offset of dV
  const T zero = T{};                  // +0 in every lane (phi of the 6-state model)
  const T phi0 = kAttitude ? x[0] : zero, phi1 = kAttitude ? x[1] : zero, phi2 = kAttitude ? x[2] : zero;
  const T dh = x[o + 5];
  const TrueState<T> t = trueState(x[o], x[o + 1], x[o + 2], x[o + 3], dh, c, n);

  if constexpr (kAttitude) {
    // eq. (3), attitude: phi x w_in^n + dw_in^n - C_b^n([dK_G]+[dG]) w_ib^b - eps^n.
    const Eigen::Vector3d& w = n.w_in;
    out[0] = (phi1 * w.z() - phi2 * w.y()) + (w.x() - (0.0 + t.w_en0)) - n.gyro_residual_n.x();
    out[1] = (phi2 * w.x() - phi0 * w.z()) + (w.y() - (t.w_ie1 + t.w_en1)) - n.gyro_residual_n.y();
    out[2] = (phi0 * w.y() - phi1 * w.x()) + (w.z() - (t.w_ie2 + t.w_en2)) - n.gyro_residual_n.z();
  }
  T* tr = out + (kAttitude ? 3 : 0);
  // eq. (3), velocity: -phi x f^n + C_b^n([dK_A]+[dA]) f^b + nabla^n + Coriolis difference.
  const Eigen::Vector3d& f = n.f_n;
  const T om0 = 2.0 * 0.0 + t.w_en0, om1 = 2.0 * t.w_ie1 + t.w_en1, om2 = 2.0 * t.w_ie2 + t.w_en2;  // 2 w_ie + w_en, true
  tr[0] = -(phi1 * f.z() - phi2 * f.y()) + n.accel_residual_n.x() - n.coriolis.x() + (om1 * t.vel2 - om2 * t.vel1);
  tr[1] = -(phi2 * f.x() - phi0 * f.z()) + n.accel_residual_n.y() - n.coriolis.y() + (om2 * t.vel0 - om0 * t.vel2);
  tr[2] = -(phi0 * f.y() - phi1 * f.x()) + n.accel_residual_n.z() - n.coriolis.z() + (om0 * t.vel1 - om1 * t.vel0);
  // g(h - dh) - g(h), expanded exactly (normalGravity is quadratic in h):
  // no cancellation of two 9.8 m/s^2 values.
  if (c.gravity_error) tr[2] += dh * (n.gravity_dh1 + dh * n.gravity_dh2);
  // eq. (3), position.
  tr[3] = n.lat_rate - t.vel1 * t.inv_rm;
  tr[4] = n.lon_rate - t.vel0 * t.inv_rn * t.sec_lat;
  tr[5] = x[o + 2];  // dV_U
}

// The sensor error states appended to eq. (2) (sensor_error_model.hpp, not in
// the paper): x[9..11] gyro bias, x[12..14] accelerometer bias and, with
// kScale, x[15..17] / x[18..20] their scale factors, all residuals of the
// compensated samples. Adds their effect to the attitude and velocity rows
// of eq. (3), exactly as SensorErrorResidual enters there (-C_b^n dw,
// +C_b^n df), and writes their first-order Gauss-Markov derivatives.
template <class T, bool kScale>
inline void addSensorErrorLanes(const T* x, const ErrorModelContext& c, const SensorStateModel& m, T* out) {
  T g[3], a[3];
  for (int i = 0; i < 3; ++i) {
    g[i] = x[9 + i];
    a[i] = x[12 + i];
    if constexpr (kScale) {
      g[i] += x[15 + i] * c.w_ib_b(i);
      a[i] += x[18 + i] * c.f_b(i);
    }
  }
  const Eigen::Matrix3d& C = c.c_bn;
  for (int r = 0; r < 3; ++r) {
    out[r] -= (C(r, 0) * g[0] + C(r, 1) * g[1]) + C(r, 2) * g[2];
    out[3 + r] += (C(r, 0) * a[0] + C(r, 1) * a[1]) + C(r, 2) * a[2];
  }
  for (int i = 0; i < 3; ++i) {
    out[9 + i] = -m.gyro_bias_rate * x[9 + i];
    out[12 + i] = -m.accel_bias_rate * x[12 + i];
    if constexpr (kScale) {
      out[15 + i] = -m.gyro_scale_rate * x[15 + i];
      out[18 + i] = -m.accel_scale_rate * x[18 + i];
    }
  }
}

// f(X) of a kDim-state error model: 6 (eq. 24), 9 (eq. 2), 15 (with the
// biases) or 21 (with the biases and scale factors).
template <class T, int kDim>
inline void dynamicsLanes(const T* x, const ErrorModelContext& c, const ErrorModelNominal& n,
                          const SensorStateModel& m, T* out) {
  static_assert(kDim == 6 || kDim == 9 || kDim == 15 || kDim == 21);
  errorDynamicsLanes<T, (kDim > 6)>(x, c, n, out);
  if constexpr (kDim > 9) addSensorErrorLanes<T, (kDim == 21)>(x, c, m, out);
}

// Heun step of eq. (6) over dt, context ctx0/n0 at the start of the interval
// and ctx1/n1 at its end.
template <class T, int kDim>
inline void heunLanes(const T* x, const ErrorModelContext& ctx0, const ErrorModelNominal& n0,
                      const ErrorModelContext& ctx1, const ErrorModelNominal& n1, const SensorStateModel& m,
                      double dt, T* out) {
  T k1[kDim], x1[kDim], k2[kDim];
  dynamicsLanes<T, kDim>(x, ctx0, n0, m, k1);
  for (int i = 0; i < kDim; ++i) x1[i] = x[i] + dt * k1[i];
  dynamicsLanes<T, kDim>(x1, ctx1, n1, m, k2);
  const double half_dt = 0.5 * dt;
  for (int i = 0; i < kDim; ++i) out[i] = x[i] + half_dt * (k1[i] + k2[i]);
}

// The 9- and 6-state steps (no sensor states).
template <class T, bool kAttitude>
inline void errorHeunLanes(const T* x, const ErrorModelContext& ctx0, const ErrorModelNominal& n0,
                           const ErrorModelContext& ctx1, const ErrorModelNominal& n1, double dt, T* out) {
  heunLanes<T, kAttitude ? 9 : 6>(x, ctx0, n0, ctx1, n1, SensorStateModel{}, dt, out);
}

}  // namespace imanav::nav::kernel
