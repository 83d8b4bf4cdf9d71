# The paper's single IMU has 1/5 of an array IMU's noise variance
# (sec. III.B.2). sim_ima has no noise scale, so a second simulator generates
# it: same motion, seed (same GNSS stream) and IMU 0 errors, white noise
# densities / sqrt(5) (configs/calibration/mems-noise-fifth.yaml).
nodes:
  sim_single:
    plugin: sim_ima
    params: {imu_count: 1, seed: "${seed}", duration: "${duration}", noise: "builtin:calibration/mems-noise-fifth.yaml", gnss_rate_hz: 0}
