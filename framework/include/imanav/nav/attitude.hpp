#pragma once
// Attitude conventions of the paper's eq. (4) (details in docs/frames.md):
//   n = East-North-Up, b = Right-Forward-Up (x right wing, y nose, z up);
//   yaw psi: heading of the nose, clockwise from north (positive towards east);
//   pitch theta: nose up positive, [-pi/2, pi/2];
//   roll gamma: right wing down positive (rotation about the nose axis y);
//   C_b^n = Rz(-psi) Rx(theta) Ry(gamma), with Rk(a) the right-handed rotation
//   of a vector by a about axis k. This is exactly the matrix printed in eq. (4).
// Quaternions are Eigen (Hamilton, active): q_nb rotates b-frame vectors into n.
#include <algorithm>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace imanav::nav {

struct EulerAngles {
  double yaw = 0.0;    // psi [rad]
  double pitch = 0.0;  // theta [rad]
  double roll = 0.0;   // gamma [rad]
};

// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

// Wraps an angle into (-pi, pi]. An angle already within [-pi, pi] skips
// the remainder (which returns it unchanged there: x / 2pi rounds to 0).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!(std::abs(a) <= std::numbers::pi)) a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

// Sines and cosines of the three Euler angles (C_b^n and the Euler-rate
// kinematics need the same ones).
struct EulerTrig {
  double cos_yaw, sin_yaw, cos_pitch, sin_pitch, cos_roll, sin_roll;
  explicit EulerTrig(const EulerAngles& e)
      : cos_yaw(std::cos(e.yaw)),
        sin_yaw(std::sin(e.yaw)),
        cos_pitch(std::cos(e.pitch)),
        sin_pitch(std::sin(e.pitch)),
        cos_roll(std::cos(e.roll)),
        sin_roll(std::sin(e.roll)) {}
};

// C_b^n of eq. (4).
inline Eigen::Matrix3d dcmFromEuler(const EulerTrig& t) {
  const double cp = t.cos_yaw, sp = t.sin_yaw;
  const double ct = t.cos_pitch, st = t.sin_pitch;
  const double cg = t.cos_roll, sg = t.sin_roll;
  Eigen::Matrix3d c;
  c << cg * cp + sg * sp * st, sp * ct, sg * cp - cg * sp * st,  //
      -cg * sp + sg * cp * st, cp * ct, -sg * sp - cg * cp * st,  //
      -sg * ct, st, cg * ct;
  return c;
}
inline Eigen::Matrix3d dcmFromEuler(const EulerAngles& e) { return dcmFromEuler(EulerTrig(e)); }

// Inverse of dcmFromEuler: theta = asin(C32), gamma = atan2(-C31, C33),
// psi = atan2(C12, C22). At |theta| = pi/2 yaw and roll are not separable;
// there the roll is set to 0 and the whole rotation about the vertical goes
// into yaw.
inline EulerAngles eulerFromDcm(const Eigen::Matrix3d& c) {
  EulerAngles e;
  e.pitch = std::asin(std::clamp(c(2, 1), -1.0, 1.0));
  if (std::abs(c(2, 1)) > 1.0 - 1e-12) {
    e.roll = 0.0;
    e.yaw = std::atan2(-c(1, 0), c(0, 0));
  } else {
    e.roll = std::atan2(-c(2, 0), c(2, 2));
    e.yaw = std::atan2(c(0, 1), c(1, 1));
  }
  return e;
}

inline Eigen::Quaterniond quatFromEuler(const EulerAngles& e) {
  return Eigen::Quaterniond(dcmFromEuler(e)).normalized();
}

inline EulerAngles eulerFromQuat(const Eigen::Quaterniond& q) { return eulerFromDcm(q.toRotationMatrix()); }

// Quaternion of the rotation by |v| about v/|v| (exact; Taylor series near 0).
inline Eigen::Quaterniond quatFromRotationVector(const Eigen::Vector3d& v) {
  const double a2 = v.squaredNorm();
  double c, s;  // cos(|v|/2), sin(|v|/2)/|v|
  if (a2 < 1e-12) {
    c = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
    s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  return Eigen::Quaterniond(c, s * v.x(), s * v.y(), s * v.z());
}

// Rotation vector of a unit quaternion, angle in [0, pi].
inline Eigen::Vector3d rotationVectorFromQuat(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double vn = q.vec().norm();
  if (vn < 1e-9) return 2.0 * q.vec() / q.w() * (1.0 - vn * vn / (3.0 * q.w() * q.w()));
  return 2.0 * std::atan2(vn, q.w()) / vn * q.vec();
}

// Attitude error phi of an estimate (eq. 2 convention): C_b^n,est =
// exp(-[phi x]) C_b^n,true, i.e. phi is the small rotation that takes the
// estimate back to the truth: q_true = quatFromRotationVector(phi) * q_est.
inline Eigen::Vector3d attitudeError(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true) {
  return rotationVectorFromQuat(q_true * q_est.conjugate());
}

}  // namespace imanav::nav
