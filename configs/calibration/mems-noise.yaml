# Stochastic error model of a low-cost (industrial/consumer) MEMS IMU, used
# for every IMU of the array after the deterministic Table 1 errors
# (docs/imu-error-model.md explains the choice). Values are per axis, 1 sigma.
gyro:
  angle_random_walk: 0.3 deg/sqrt(h)       # 0.005 deg/s/sqrt(Hz)
  bias_instability: 10 deg/h               # first-order Gauss-Markov sigma
  bias_correlation_time: 300 s
  rate_random_walk: 3 deg/h/sqrt(h)
  quantization: 1e-6 rad                   # angle-increment LSB
  range: 1000 deg/s
accel:
  velocity_random_walk: 0.1 m/s/sqrt(h)    # ~170 ug/sqrt(Hz)
  bias_instability: 0.1 mg
  bias_correlation_time: 300 s
  acceleration_random_walk: 0.03 m/s/sqrt(h)/h
  quantization: 1e-5 m/s                   # velocity-increment LSB
  range: 16 g
