# 600 s at rest (for static-drift and alignment tests).
imu_rate: 100 Hz
initial:
  latitude: 31.29 deg
  longitude: 121.50 deg
  height: 20 m
  speed: 0 m/s
  yaw: 30 deg
  pitch: 2 deg
  roll: -1 deg
segments:
  - {type: static, duration: 600 s}
