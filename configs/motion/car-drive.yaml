# A 380 s car drive (issue #15): 30 s static start, then a road-like course
# of accelerations, cruises and turns at 8-18 m/s, back to rest for the last
# 5 s. `imanav sim-drive` simulates it as a recording in KF-GINS files
# (docs/kfgins.md); the turns and speed changes make the IMU's biases and
# scale factors observable to the 15/21-state filter. Ten 15 s GNSS outages
# (70 s + 30 s k, k = 0..9) fall in the moving part.
#
# Kinematics: framework/include/imanav/nav/motion.hpp (velocity along the
# nose, C3-smooth ramps). The static pitch and roll are the road's slope;
# heading_change > 0 turns right.
imu_rate: 100 Hz
initial:
  latitude: 30.5 deg
  longitude: 114.3 deg
  height: 25 m
  speed: 0 m/s
  yaw: -60 deg
  pitch: 1.5 deg
  roll: -2 deg
segments:
  - {type: static, duration: 30 s}
  - {type: accelerate, duration: 10 s, speed_change: 12 m/s}
  - {type: cruise, duration: 20 s}
  - {type: turn, duration: 15 s, heading_change: 90 deg}
  - {type: cruise, duration: 20 s}
  - {type: accelerate, duration: 8 s, speed_change: 6 m/s}
  - {type: turn, duration: 15 s, heading_change: -120 deg}
  - {type: cruise, duration: 25 s}
  - {type: decelerate, duration: 10 s, speed_change: -10 m/s}
  - {type: turn, duration: 20 s, heading_change: 150 deg}
  - {type: accelerate, duration: 10 s, speed_change: 8 m/s}
  - {type: cruise, duration: 30 s}
  - {type: turn, duration: 15 s, heading_change: -90 deg}
  - {type: cruise, duration: 25 s}
  - {type: decelerate, duration: 8 s, speed_change: -6 m/s}
  - {type: turn, duration: 20 s, heading_change: 100 deg}
  - {type: cruise, duration: 40 s}
  - {type: turn, duration: 15 s, heading_change: -80 deg}
  - {type: accelerate, duration: 10 s, speed_change: 5 m/s}
  - {type: cruise, duration: 14 s}
  - {type: decelerate, duration: 15 s, speed_change: -15 m/s}
  - {type: static, duration: 5 s}
