#pragma once
// Node SDK: runtime messages <-> navigation types, and the NavSolution flags
// that report a GNSS decision or the IMUs in use.
#include <cstdint>

#include "imanav/fusion/decisions.hpp"
#include "imanav/fusion/sensor_states.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::nodes {

inline nav::ImuMeasurement toMeasurement(const ImuSample& s) {
  nav::ImuMeasurement m;
  m.t = s.header.t;
  m.imu_index = static_cast<int>(s.imu_index);
  m.gyro = s.angular_rate;
  m.accel = s.specific_force;
  return m;
}

inline nav::GnssMeasurement toMeasurement(const GnssFix& f) {
  nav::GnssMeasurement g;
  g.t = f.header.t;
  g.llh = f.llh;
  g.vel_enu = f.vel_enu;
  g.pos_std_enu = f.pos_std_enu;
  g.vel_std_enu = f.vel_std_enu;
  g.valid = f.valid;
  g.has_velocity = f.has_velocity;
  return g;
}

inline GnssFix toMessage(const nav::GnssMeasurement& g, std::uint64_t seq) {
  GnssFix f;
  f.header = {g.t, seq};
  f.llh = g.llh;
  f.vel_enu = g.vel_enu;
  f.pos_std_enu = g.pos_std_enu;
  f.vel_std_enu = g.vel_std_enu;
  f.valid = g.valid;
  f.has_velocity = g.has_velocity;
  return f;
}

inline nav::NavState toState(const NavSolution& n) {
  nav::NavState s;
  s.t = n.header.t;
  s.q_nb = n.q_nb;
  s.vel_enu = n.vel_enu;
  s.llh = n.llh;
  return s;
}

// Time, attitude, velocity and position of `x` into `out` (header.seq,
// producer, flags and covariance untouched).
inline void fillSolution(NavSolution& out, const nav::NavState& x) {
  out.header.t = x.t;
  out.q_nb = x.q_nb;
  out.vel_enu = x.vel_enu;
  out.llh = x.llh;
}

// The array's common sensor correction (the alignment's gyro bias, then
// layer 3's sensor states absorbed at every re-centring) as the message the
// joint filter sends on `correction`: x = [gyro bias rad/s, accel bias
// m/s^2, gyro scale, accel scale], dim 12. The total, not an increment.
inline constexpr std::uint32_t kSensorCorrectionDim = 12;

inline ErrorStateEstimate toMessage(const fusion::SensorCorrection& c, Timestamp t, std::uint64_t seq) {
  ErrorStateEstimate e;
  e.header = {t, seq};
  e.dim = kSensorCorrectionDim;
  e.x.segment<3>(0) = c.gyro_bias;
  e.x.segment<3>(3) = c.accel_bias;
  e.x.segment<3>(6) = c.gyro_scale;
  e.x.segment<3>(9) = c.accel_scale;
  return e;
}

inline fusion::SensorCorrection toCorrection(const ErrorStateEstimate& e) {
  fusion::SensorCorrection c;
  c.gyro_bias = e.x.segment<3>(0);
  c.accel_bias = e.x.segment<3>(3);
  c.gyro_scale = e.x.segment<3>(6);
  c.accel_scale = e.x.segment<3>(9);
  return c;
}

// NavSolution flags for the GNSS decision of the epoch stamped t.
inline std::uint32_t gnssFlags(const fusion::GnssDecision& d, Timestamp t) {
  if (d.epoch_t != t) return 0;
  if (d.verdict == fusion::GnssVerdict::kAccepted)
    return kNavGnssAided | (d.recovered ? kNavGnssGateReopened : 0u) | (d.before_armed ? kNavGnssBeforeArmed : 0u);
  if (d.verdict == fusion::GnssVerdict::kGated || d.verdict == fusion::GnssVerdict::kInvalid ||
      d.verdict == fusion::GnssVerdict::kFilterError)
    return kNavGnssRejected;
  return 0;
}

// Bits 0..n-1 of `included` (NavSolution::imus_mask).
inline std::uint64_t imuMask(const bool* included, int n) {
  std::uint64_t m = 0;
  for (int i = 0; i < n; ++i)
    if (included[i]) m |= std::uint64_t{1} << i;
  return m;
}

}  // namespace imanav::nodes
