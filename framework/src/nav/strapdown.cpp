#include "imanav/nav/strapdown.hpp"

#include <cmath>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::nav {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

struct VelocityIncrement {
  Eigen::Vector3d specific_force;  // C_b^n part, including n-frame rotation
  Eigen::Vector3d gravity_coriolis;
};

// Velocity increment over dt with the earth terms evaluated at (llh, vel).
VelocityIncrement velocityIncrement(const Eigen::Matrix3d& c_bn0, const Eigen::Vector3d& dv_sf_b, const EarthTerms& e,
                                    const Eigen::Vector3d& vel, double dt) {
  const Eigen::Vector3d w_ie = e.earthRate();
  const Eigen::Vector3d w_en = e.transportRate(vel);
  const Eigen::Vector3d zeta_half = 0.5 * (w_ie + w_en) * dt;
  VelocityIncrement out;
  out.specific_force = (Eigen::Matrix3d::Identity() - skew(zeta_half)) * (c_bn0 * dv_sf_b);
  out.gravity_coriolis = (e.gravity() - (2.0 * w_ie + w_en).cross(vel)) * dt;
  return out;
}

}  // namespace

void Strapdown::initialize(const NavState& state) {
  state_ = state;
  state_.q_nb.normalize();
  prev_gyro_.setZero();
  prev_accel_.setZero();
  prev_dt_ = 0.0;
  initialized_ = true;
  primed_ = false;
}

StrapdownStatus Strapdown::update(const ImuMeasurement& m) {
  if (!initialized_) return StrapdownStatus::kNotInitialized;
  if (!finite(m.gyro) || !finite(m.accel)) return StrapdownStatus::kNonFinite;
  if (!primed_) {
    prev_gyro_ = m.gyro;
    prev_accel_ = m.accel;
    prev_dt_ = 0.0;
    state_.t = m.t;
    primed_ = true;
    return StrapdownStatus::kPrimed;
  }
  if (m.t <= state_.t) return StrapdownStatus::kBadTime;
  const double dt = toSeconds(m.t - state_.t);

  const Eigen::Vector3d dth = m.gyro * dt;
  const Eigen::Vector3d dvb = m.accel * dt;
  const double dt_prev = prev_dt_ > 0.0 ? prev_dt_ : dt;
  const Eigen::Vector3d dth_p = prev_gyro_ * dt_prev;
  const Eigen::Vector3d dv_p = prev_accel_ * dt_prev;

  const Eigen::Vector3d llh0 = state_.llh;
  const Eigen::Vector3d v0 = state_.vel_enu;
  const Eigen::Matrix3d c_bn0 = state_.q_nb.toRotationMatrix();

  // Velocity: rotation compensation (Savage's closed form, exact for a
  // constant rate and specific force over the interval: the first-order term
  // is dtheta x dv / 2, the second-order one dtheta x (dtheta x dv) / 6) and
  // the two-sample sculling correction, in the body frame.
  const double a2 = dth.squaredNorm();
  const double c1 = a2 < 1e-8 ? 0.5 - a2 / 24.0 : (1.0 - std::cos(std::sqrt(a2))) / a2;
  const double c2 = a2 < 1e-8 ? 1.0 / 6.0 - a2 / 120.0 : (1.0 - std::sin(std::sqrt(a2)) / std::sqrt(a2)) / a2;
  const Eigen::Vector3d dth_x_dv = dth.cross(dvb);
  const Eigen::Vector3d dv_sf_b =
      dvb + c1 * dth_x_dv + c2 * dth.cross(dth_x_dv) + (dth_p.cross(dvb) + dv_p.cross(dth)) / 12.0;
  // Pass 1: earth terms at the start, to extrapolate the interval mid-point.
  const EarthTerms earth0(llh0);
  const VelocityIncrement inc0 = velocityIncrement(c_bn0, dv_sf_b, earth0, v0, dt);
  const Eigen::Vector3d v_mid = v0 + 0.5 * (inc0.specific_force + inc0.gravity_coriolis);
  const Eigen::Vector3d llh_mid = llh0 + earth0.llhRate(v_mid) * (0.5 * dt);
  // Pass 2: earth terms at the mid-point.
  const VelocityIncrement inc = velocityIncrement(c_bn0, dv_sf_b, EarthTerms(llh_mid), v_mid, dt);
  const Eigen::Vector3d v1 = v0 + inc.specific_force + inc.gravity_coriolis;

  // Position: trapezoidal velocity, radii at the mid-point.
  const Eigen::Vector3d v_avg = 0.5 * (v0 + v1);
  const Eigen::Vector3d llh_half = llh0 + earth0.llhRate(v_avg) * (0.5 * dt);
  const EarthTerms earth_half(llh_half);
  Eigen::Vector3d llh1 = llh0 + earth_half.llhRate(v_avg) * dt;
  llh1.y() = wrapAngle(llh1.y());

  // Attitude: two-sample coning correction, n-frame rotation at the mid-point.
  const Eigen::Vector3d zeta = (earth_half.earthRate() + earth_half.transportRate(v_avg)) * dt;
  const Eigen::Vector3d phi = dth + dth_p.cross(dth) / 12.0;
  Eigen::Quaterniond q1 = quatFromRotationVector(-zeta) * state_.q_nb * quatFromRotationVector(phi);
  q1.normalize();

  if (!finite(v1) || !finite(llh1) || !q1.coeffs().allFinite()) return StrapdownStatus::kNonFinite;

  state_.t = m.t;
  state_.q_nb = q1;
  state_.vel_enu = v1;
  state_.llh = llh1;
  prev_gyro_ = m.gyro;
  prev_accel_ = m.accel;
  prev_dt_ = dt;
  return StrapdownStatus::kUpdated;
}

void Strapdown::applyCorrection(const Eigen::Vector3d& phi, const Eigen::Vector3d& dv, const Eigen::Vector3d& dpos) {
  state_.q_nb = (quatFromRotationVector(phi) * state_.q_nb).normalized();
  state_.vel_enu -= dv;
  state_.llh -= dpos;
}

}  // namespace imanav::nav
