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
# Added to compare.yaml's connections (included connections add up).
connections:
  - sim.truth -> metrics_outages.truth
  - single_imu_gps.nav -> metrics_outages.nav
  - three_layer.nav -> metrics_outages.nav
  - three_layer_faithful.nav -> metrics_outages.nav
  - virtual_imu.nav -> metrics_outages.nav
  - single_imu_inertial.nav -> metrics_outages.nav
