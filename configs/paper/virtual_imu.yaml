# Array baseline: sensor-level virtual IMU + single GNSS/INS filter.
# GNSS gate (docs/fusion.md): the paper presets keep the gate as it was
# before issue #15, armed from the first fix and re-opened by raising the
# measured states' variances (gnss_gate_after_fixes: 0,
# gnss_gate_inflation: measured_states); the defaults arm it after 20 fixes
# and scale the whole covariance.
include: base.yaml
graph: paper-virtual-imu
nodes:
  virtual_imu:
    plugin: virtual_imu_gps
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
connections:
  - sim.truth -> virtual_imu.init
  - sim.gnss -> virtual_imu.gnss
  - sim.imu -> virtual_imu.imu
  - sim.truth -> metrics.truth
  - virtual_imu.nav -> metrics.nav
  - virtual_imu.nav -> writer.nav
