# GPS + single IMU (Table 2, "GPS/IMU"): the 1/5-variance IMU of single_sim.yaml,
# Table 1 errors of IMU 0 calibrated out, 9-state closed-loop GNSS/INS.
# GNSS gate (docs/fusion.md): the paper presets keep the gate as it was
# before issue #15, armed from the first fix and re-opened by raising the
# measured states' variances (gnss_gate_after_fixes: 0,
# gnss_gate_inflation: measured_states); the defaults arm it after 20 fixes
# and scale the whole covariance.
include: [base.yaml, single_sim.yaml]
graph: paper-single-imu-gps
nodes:
  single_imu_gps:
    plugin: single_imu_gps
    # Q from the data's own noise model (white noise already 1/5).
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_index: 0, noise: "builtin:calibration/mems-noise-fifth.yaml", noise_scale: 1.0, gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
connections:
  - sim.truth -> single_imu_gps.init
  - sim.gnss -> single_imu_gps.gnss
  - sim_single.imu[0] -> single_imu_gps.imu
  - sim.truth -> metrics.truth
  - single_imu_gps.nav -> metrics.nav
  - single_imu_gps.nav -> writer.nav
