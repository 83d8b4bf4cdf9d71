# The car drive of car-drive.yaml made 520 s long (52,000 IMU epochs at
# 100 Hz): the wall-time benchmark of an imported KF-GINS pipeline
# (docs/performance.md). Same start; two more loops of turns at the end.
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
  - {type: turn, duration: 20 s, heading_change: 120 deg}
  - {type: cruise, duration: 40 s}
  - {type: decelerate, duration: 10 s, speed_change: -5 m/s}
  - {type: turn, duration: 15 s, heading_change: -100 deg}
  - {type: cruise, duration: 35 s}
  - {type: turn, duration: 20 s, heading_change: 90 deg}
  - {type: decelerate, duration: 15 s, speed_change: -10 m/s}
  - {type: static, duration: 5 s}
