#include "imanav/nav/motion_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "imanav/base/units.hpp"

namespace imanav::nav {
namespace {

// Septic smoothstep S(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7 on [0, 1]: S(0) = 0,
// S(1) = 1, first three derivatives zero at both ends.
double smooth(double x) { return x * x * x * x * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x))); }
double smoothDerivative(double x) {
  const double y = x * (1.0 - x);
  return 140.0 * y * y * y;
}
// Integral of S from 0 to x: 7x^5 - 14x^6 + 10x^7 - 2.5x^8 (equals 1/2 at x = 1).
double smoothIntegral(double x) {
  return x * x * x * x * x * (7.0 + x * (-14.0 + x * (10.0 - 2.5 * x)));
}

// Plateau window p(tau) on [0, T]: rises by S over the first `ramp`, equals
// 1, falls symmetrically over the last `ramp`.
struct Window {
  double p, dp, integral;  // p, dp/dtau, int_0^tau p
};

Window window(double tau, double T, double ramp) {
  const double total = T - ramp;  // integral over [0, T]
  if (tau < ramp) {
    const double x = tau / ramp;
    return {smooth(x), smoothDerivative(x) / ramp, ramp * smoothIntegral(x)};
  }
  if (tau > T - ramp) {
    const double x = (T - tau) / ramp;
    return {smooth(x), -smoothDerivative(x) / ramp, total - ramp * smoothIntegral(x)};
  }
  return {1.0, 0.0, 0.5 * ramp + (tau - ramp)};
}

constexpr double kMaxPitch = 80.0 * std::numbers::pi / 180.0;

}  // namespace

MotionProfile::MotionProfile(const MotionDefinition& def) {
  if (def.segments.empty()) throw MotionError(-1, "motion definition has no segment");
  double v = def.initial_speed;
  double yaw = def.initial_attitude.yaw, pitch = def.initial_attitude.pitch, roll = def.initial_attitude.roll;
  if (v < 0.0) throw MotionError(-1, "initial speed must be non-negative");
  if (std::abs(pitch) > kMaxPitch) throw MotionError(-1, "initial pitch beyond +-80 deg");
  double t = 0.0;
  for (std::size_t i = 0; i < def.segments.size(); ++i) {
    const MotionSegment& m = def.segments[i];
    const int idx = static_cast<int>(i);
    const std::string name = std::string("segment ") + std::to_string(i) + " (" + segmentTypeName(m.type) + ")";
    if (!(m.duration > 0.0)) throw MotionError(idx, name + ": duration must be positive");
    Segment s;
    s.start = t;
    s.duration = m.duration;
    s.ramp = m.ramp > 0.0 ? m.ramp : std::min(5.0, 0.25 * m.duration);
    if (s.ramp > 0.5 * m.duration) throw MotionError(idx, name + ": ramp longer than half the duration");
    s.v0 = v;
    s.yaw0 = yaw;
    s.pitch0 = pitch;
    s.roll0 = roll;
    switch (m.type) {
      case SegmentType::kStatic:
        if (v != 0.0) throw MotionError(idx, name + ": a static segment needs zero speed");
        break;
      case SegmentType::kAccelerate:
      case SegmentType::kDecelerate:
        s.dv = m.speed_change;
        if (v + s.dv < 0.0) throw MotionError(idx, name + ": speed would become negative");
        break;
      case SegmentType::kClimb:
      case SegmentType::kDescend:
        if (!(v > std::abs(m.climb_rate))) throw MotionError(idx, name + ": climb rate exceeds the speed");
        s.pitch_pulse = std::asin(m.climb_rate / v) - pitch;
        break;
      case SegmentType::kTurn:
        if (!(v > 0.0)) throw MotionError(idx, name + ": a coordinated turn needs a positive speed");
        s.dyaw = m.heading_change;
        s.coordinated = true;
        break;
      case SegmentType::kPitch:
        s.dpitch = m.pitch_change;
        s.pitch_pulse = m.pitch_pulse;
        break;
      case SegmentType::kRoll:
        s.droll = m.roll_change;
        s.roll_pulse = m.roll_pulse;
        break;
      default:
        break;
    }
    if (std::abs(pitch + s.dpitch) > kMaxPitch || std::abs(pitch + s.pitch_pulse) > kMaxPitch ||
        std::abs(pitch + s.dpitch + s.pitch_pulse) > kMaxPitch) {
      throw MotionError(idx, name + ": pitch would exceed +-80 deg");
    }
    if (s.coordinated) {
      const double peak_rate = std::abs(s.dyaw) / (s.duration - s.ramp);
      if (std::atan(v * peak_rate / units::kStandardGravity) > 75.0 * std::numbers::pi / 180.0) {
        throw MotionError(idx, name + ": turn too tight (bank above 75 deg)");
      }
    }
    segments_.push_back(s);
    v += s.dv;
    yaw += s.dyaw;
    pitch += s.dpitch;
    roll += s.droll;
    t += m.duration;
  }
  duration_ = t;
}

KinematicPoint MotionProfile::evaluate(const Segment& s, double tau) const {
  const Window w = window(tau, s.duration, s.ramp);
  const double step = w.integral / (s.duration - s.ramp);  // 0 -> 1
  const double step_rate = w.p / (s.duration - s.ramp);
  const double step_acc = w.dp / (s.duration - s.ramp);
  KinematicPoint k;
  k.speed = s.v0 + s.dv * step;
  k.speed_rate = s.dv * step_rate;
  k.euler.yaw = s.yaw0 + s.dyaw * step;
  k.euler_rate.yaw = s.dyaw * step_rate;
  k.euler.pitch = s.pitch0 + s.dpitch * step + s.pitch_pulse * w.p;
  k.euler_rate.pitch = s.dpitch * step_rate + s.pitch_pulse * w.dp;
  k.euler.roll = s.roll0 + s.droll * step + s.roll_pulse * w.p;
  k.euler_rate.roll = s.droll * step_rate + s.roll_pulse * w.dp;
  if (s.coordinated) {
    // Bank for a coordinated turn: tan(gamma) = V yaw_rate / g.
    const double g = units::kStandardGravity;
    const double u = k.speed * k.euler_rate.yaw / g;
    const double u_dot = (k.speed_rate * k.euler_rate.yaw + k.speed * s.dyaw * step_acc) / g;
    k.euler.roll += std::atan(u);
    k.euler_rate.roll += u_dot / (1.0 + u * u);
  }
  return k;
}

KinematicPoint MotionProfile::at(double t) const {
  if (t <= 0.0) {
    KinematicPoint k = evaluate(segments_.front(), 0.0);
    k.speed_rate = 0.0;
    k.euler_rate = {};
    return k;
  }
  if (t >= duration_) {
    const Segment& s = segments_.back();
    KinematicPoint k = evaluate(s, s.duration);
    k.speed_rate = 0.0;
    k.euler_rate = {};
    return k;
  }
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double v, const Segment& s) { return v < s.start; });
  const Segment& s = *(it - 1);
  return evaluate(s, std::min(t - s.start, s.duration));
}

}  // namespace imanav::nav
