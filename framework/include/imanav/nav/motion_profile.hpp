#pragma once
// Closed-form kinematic profile of a MotionDefinition: speed, Euler angles
// and their first time derivatives at any time t in [0, duration]. Used by
// the trajectory generator; exposed for tests and tools.
#include <stdexcept>
#include <vector>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/motion.hpp"

namespace imanav::nav {

// Raised by MotionProfile for an infeasible definition; names the segment.
class MotionError : public std::invalid_argument {
 public:
  MotionError(int segment, const std::string& what) : std::invalid_argument(what), segment_(segment) {}
  int segment() const { return segment_; }  // -1: the whole definition

 private:
  int segment_;
};

struct KinematicPoint {
  double speed = 0.0, speed_rate = 0.0;  // V, dV/dt along the nose
  EulerAngles euler;                     // psi, theta, gamma
  EulerAngles euler_rate;                // their time derivatives
};

class MotionProfile {
 public:
  explicit MotionProfile(const MotionDefinition& def);

  double duration() const { return duration_; }
  // t is clamped to [0, duration]: before/after, the end state is held.
  KinematicPoint at(double t) const;

 private:
  struct Segment {
    double start = 0.0, duration = 0.0, ramp = 0.0;
    double v0 = 0.0, yaw0 = 0.0, pitch0 = 0.0, roll0 = 0.0;
    double dv = 0.0, dyaw = 0.0, dpitch = 0.0, pitch_pulse = 0.0, droll = 0.0, roll_pulse = 0.0;
    bool coordinated = false;
  };
  KinematicPoint evaluate(const Segment& s, double tau) const;

  std::vector<Segment> segments_;
  double duration_ = 0.0;
};

}  // namespace imanav::nav
