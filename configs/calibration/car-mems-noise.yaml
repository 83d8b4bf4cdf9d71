# Stochastic error model of the simulated car drive's industrial MEMS IMU
# (`imanav sim-drive`): white noise and first-order Gauss-Markov bias drift,
# per axis, 1 sigma. `imanav sim-drive` writes the same values into the
# drive's kf-gins.yaml (imunoise: arw, vrw, gbstd, abstd, corrtime).
gyro:
  angle_random_walk: 0.3 deg/sqrt(h)
  bias_instability: 10 deg/h
  bias_correlation_time: 1800 s
accel:
  velocity_random_walk: 0.1 m/s/sqrt(h)
  bias_instability: 0.1 mg
  bias_correlation_time: 1800 s
