# 600 s UAV flight in the spirit of the paper's Fig. 3 (section III.A):
# climbing, turning, accelerating, decelerating, pitching and rolling, at
# 25-50 m/s near Shanghai. 60000 IMU intervals at 100 Hz.
#
# Kinematics (framework/include/imanav/nav/motion.hpp): the velocity is along
# the nose, every change is C3-smooth over `ramp` (default min(5 s, T/4)).
# Angles follow eq. (4): yaw clockwise from north, pitch nose up, roll right
# wing down. heading_change > 0 turns right; turns are coordinated.
imu_rate: 100 Hz
initial:
  latitude: 31.29 deg
  longitude: 121.50 deg
  height: 500 m
  speed: 30 m/s
  yaw: 60 deg
  pitch: 0 deg
  roll: 0 deg
segments:
  - {type: cruise, duration: 20 s}
  - {type: climb, duration: 60 s, climb_rate: 4 m/s}
  - {type: turn, duration: 40 s, heading_change: 90 deg}
  - {type: accelerate, duration: 20 s, speed_change: 20 m/s}
  - {type: cruise, duration: 30 s}
  - {type: pitch, duration: 10 s, pitch_change: 8 deg}
  - {type: cruise, duration: 20 s}
  - {type: pitch, duration: 10 s, pitch_change: -8 deg}
  - {type: roll, duration: 20 s, roll_pulse: 30 deg}
  - {type: turn, duration: 60 s, heading_change: -150 deg}
  - {type: decelerate, duration: 20 s, speed_change: -25 m/s}
  - {type: cruise, duration: 30 s}
  - {type: descend, duration: 60 s, climb_rate: -3 m/s}
  - {type: roll, duration: 10 s, roll_change: 20 deg}
  - {type: roll, duration: 10 s, roll_change: -20 deg}
  - {type: turn, duration: 50 s, heading_change: 120 deg}
  - {type: accelerate, duration: 20 s, speed_change: 15 m/s}
  - {type: pitch, duration: 20 s, pitch_pulse: 10 deg}
  - {type: climb, duration: 40 s, climb_rate: 5 m/s}
  - {type: turn, duration: 30 s, heading_change: -60 deg}
  - {type: cruise, duration: 20 s}
