format: imanav-calibration-session
version: 1
imu_count: 1
imu_rate: 100 Hz
latitude: 30.5 deg
reference_imu: 0
