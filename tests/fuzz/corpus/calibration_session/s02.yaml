format: imanav-calibration-session
version: 1
imu_count: 1
imu_rate: 100 Hz
latitude: 30.5 deg
reference_imu: 0
face_normal_std: 1e-3 rad
segments:
  - {type: static, start: 0.0, end: 0.9, face: 0, face_normal: [0, 0, 1]}
  - {type: rotation, start: 0.9, end: 1.0}
  - {type: static, start: 1.0, end: 1.9, face: 1, face_normal: [0, 0, 1]}
