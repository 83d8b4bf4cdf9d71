format: imanav-dataset
version: 1
imu_count: 2
imu_rate_hz: 100
gnss_rate_hz: 10
description: "sample: 0.4 s level and still at 30.44 N 114.47 E, two IMUs 10 cm apart"
imu_mounts:
  - position_b_m: [-0.05, 0, 0]
    q_bs_wxyz: [1, 0, 0, 0]
  - position_b_m: [0.05, 0, 0]
    q_bs_wxyz: [0, 1, 0, 0]
