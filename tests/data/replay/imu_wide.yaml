# ImuCsvOptions for imu_wide.csv (see docs/data-formats.md, "IMU CSV").
file: imu_wide.csv
delimiter: comma
header: true
time_column: time_ms
time_unit: ms
time_offset_s: -1.0
gyro_unit: deg/s
accel_unit: g
imus:
  - index: 0
    gyro: [imu0_gx, imu0_gy, imu0_gz]
    accel: [imu0_ax, imu0_ay, imu0_az]
  - index: 1
    gyro: [imu1_gx, imu1_gy, imu1_gz]
    accel: [imu1_ax, imu1_ay, imu1_az]
    axes: [x, -y, -z]
validation:
  max_gap_factor: 5
