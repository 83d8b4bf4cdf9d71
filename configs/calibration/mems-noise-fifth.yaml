# The paper's single IMU (sec. III.B.2): "measurement noise covariance one
# fifth of the array IMUs'". mems-noise.yaml with the white-noise densities
# (angle and velocity random walk) divided by sqrt(5), i.e. 1/5 of the
# variance; bias instability, bias random walk, quantization and range are
# kept, as in tests/fusion/scenario.cpp (scaledWhiteNoise): v^j of eq. (1) is
# the only noise of the paper's model. Used by a second sim_ima node in
# configs/paper/ (sim_ima has no noise scale parameter).
gyro:
  angle_random_walk: 0.1341641 deg/sqrt(h)  # 0.3 / sqrt(5)
  bias_instability: 10 deg/h
  bias_correlation_time: 300 s
  rate_random_walk: 3 deg/h/sqrt(h)
  quantization: 1e-6 rad
  range: 1000 deg/s
accel:
  velocity_random_walk: 0.04472136 m/s/sqrt(h)  # 0.1 / sqrt(5)
  bias_instability: 0.1 mg
  bias_correlation_time: 300 s
  acceleration_random_walk: 0.03 m/s/sqrt(h)/h
  quantization: 1e-5 m/s
  range: 16 g
