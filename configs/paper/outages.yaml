# The comparison of compare.yaml with four 30 s GNSS outages, to show what
# the array buys when GPS is gone (cf. the i2Nav 16-IMU array study: single
# IMU 6.98 m, calibrated array 1.92 m horizontal RMS over outages).
# `metrics` scores the whole run (summary.json); `metrics_outages` only the
# outage windows (summary-outages.json).
#   imanav run configs/paper/outages.yaml --out runs/outages [--runs N]
include: compare.yaml
graph: paper-outages
nodes:
  sim:
    params: {gnss_outages: [100, 130, 250, 280, 400, 430, 520, 550]}
  metrics_outages:
    plugin: metrics
    params:
      windows: [100, 130, 250, 280, 400, 430, 520, 550]
      summary: summary-outages.json
      series: false
connections:
  - sim.gnss -> gps_only.gnss
  - sim.truth -> single_imu_gps.init
  - sim.gnss -> single_imu_gps.gnss
  - sim_single.imu[0] -> single_imu_gps.imu
  - sim.truth -> three_layer.init
  - sim.gnss -> three_layer.gnss
  - sim.imu -> three_layer.imu
  - sim.truth -> three_layer_faithful.init
  - sim.gnss -> three_layer_faithful.gnss
  - sim.imu -> three_layer_faithful.imu
  - sim.truth -> virtual_imu.init
  - sim.gnss -> virtual_imu.gnss
  - sim.imu -> virtual_imu.imu
  - sim.truth -> metrics.truth
  - gps_only.nav -> metrics.nav
  - single_imu_gps.nav -> metrics.nav
  - three_layer.nav -> metrics.nav
  - three_layer_faithful.nav -> metrics.nav
  - virtual_imu.nav -> metrics.nav
  - sim.truth -> metrics_outages.truth
  - single_imu_gps.nav -> metrics_outages.nav
  - three_layer.nav -> metrics_outages.nav
  - three_layer_faithful.nav -> metrics_outages.nav
  - virtual_imu.nav -> metrics_outages.nav
  - sim.truth -> writer.nav
  - gps_only.nav -> writer.nav
  - single_imu_gps.nav -> writer.nav
  - three_layer.nav -> writer.nav
  - three_layer_faithful.nav -> writer.nav
  - virtual_imu.nav -> writer.nav
