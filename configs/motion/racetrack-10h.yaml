# A 10-hour racetrack flight for the soak (tools/soak.py,
# docs/reliability.md): 20 laps of 30 minutes at 30 m/s near Shanghai, each
# two 180 deg turns, a 120 m climb and the descent back. 3.6 million IMU
# intervals at 100 Hz. Same kinematics as paper-flight.yaml.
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
  # lap 1
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 2
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 3
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 4
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 5
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 6
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 7
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 8
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 9
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 10
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 11
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 12
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 13
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 14
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 15
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 16
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 17
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 18
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 19
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  # lap 20
  - {type: cruise, duration: 400 s}
  - {type: climb, duration: 60 s, climb_rate: 2 m/s}
  - {type: cruise, duration: 400 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
  - {type: cruise, duration: 400 s}
  - {type: descend, duration: 60 s, climb_rate: -2 m/s}
  - {type: cruise, duration: 360 s}
  - {type: turn, duration: 60 s, heading_change: 180 deg}
