#pragma once
// Motion definition of a simulated flight (configs/motion/*.yaml, read by
// io::loadMotionDefinition in imanav/io/nav_yaml.hpp): an initial
// state and a sequence of manoeuvre segments. Kinematic model: the velocity is
// along the body nose axis (no angle of attack or sideslip),
// v^n = C_b^n [0, V, 0]^T, so the flight-path angle equals the pitch and the
// track equals the yaw. Every change is shaped by C3-smooth ramps (septic
// smoothstep), so angular rate and specific force are C2 in time.
#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "imanav/nav/attitude.hpp"

namespace imanav::nav {

enum class SegmentType {
  kStatic,      // at rest (speed must be 0); nothing changes
  kHold,        // nothing changes (synonym: cruise)
  kCruise,
  kAccelerate,  // speed step: speed_change > 0
  kDecelerate,  // speed step: speed_change < 0
  kClimb,       // pitch pulse up to a vertical speed climb_rate > 0, back at the end
  kDescend,     // same with climb_rate < 0
  kTurn,        // coordinated turn: heading step heading_change, bank = atan(V yaw_rate / g)
  kPitch,       // pitch step (pitch_change) and/or pulse (pitch_pulse)
  kRoll,        // roll step (roll_change) and/or pulse (roll_pulse)
};

struct MotionSegment {
  SegmentType type = SegmentType::kHold;
  double duration = 0.0;        // [s], a whole number of IMU periods
  double ramp = 0.0;            // transition time [s] at each end; <= 0: min(5 s, duration/4)
  double speed_change = 0.0;    // [m/s]
  double climb_rate = 0.0;      // vertical speed at the plateau [m/s]
  double heading_change = 0.0;  // [rad], positive clockwise (to the right)
  double pitch_change = 0.0;    // [rad]
  double pitch_pulse = 0.0;     // [rad]
  double roll_change = 0.0;     // [rad]
  double roll_pulse = 0.0;      // [rad]
};

struct MotionDefinition {
  double imu_rate = 100.0;                         // [Hz]
  Eigen::Vector3d initial_llh = Eigen::Vector3d::Zero();  // rad, rad, m
  double initial_speed = 0.0;                      // [m/s] along the nose
  EulerAngles initial_attitude;
  std::vector<MotionSegment> segments;

  double duration() const;
};

// The segment type names of the motion files.
inline constexpr std::array<std::pair<const char*, SegmentType>, 10> kSegmentTypeNames{{
    {"static", SegmentType::kStatic},
    {"hold", SegmentType::kHold},
    {"cruise", SegmentType::kCruise},
    {"accelerate", SegmentType::kAccelerate},
    {"decelerate", SegmentType::kDecelerate},
    {"climb", SegmentType::kClimb},
    {"descend", SegmentType::kDescend},
    {"turn", SegmentType::kTurn},
    {"pitch", SegmentType::kPitch},
    {"roll", SegmentType::kRoll},
}};

const char* segmentTypeName(SegmentType t);

}  // namespace imanav::nav
