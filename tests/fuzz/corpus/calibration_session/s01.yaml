format: imanav-calibration-session
version: 1
imu_count: 1
imu_rate: 100 Hz
gravity: 9.7936 m/s^2
reference_imu: 0
accel_range: 16 g
gyro_range: 2000 deg/s
imu_names: [board]
detection: {window: 1 s, gyro_ratio: 3, accel_ratio: 3, min_static: 0.5 s, margin: 0.1 s}
