# Free-inertial demo: the paper's 600 s flight with a 5-IMU array (Table 1
# errors + MEMS noise). IMU 0 is navigated twice, raw and calibrated with
# the Table 1 values, both initialised from the truth; all three solutions
# go to <out>/{truth,raw_0,calibrated_0}.csv, and the metrics node scores
# both against the truth (<out>/summary.json, <out>/errors/*.csv).
#   imanav run configs/demo/free-inertial.yaml --out runs/free
graph: free-inertial
vars: {seed: 1}
nodes:
  sim:
    plugin: sim_ima
    params: {imu_count: 5, seed: "${seed}"}
  raw_0:
    plugin: strapdown
    params: {imu_index: 0}
  calibrated_0:
    plugin: strapdown
    params: {imu_index: 0, calibration: "builtin:calibration/paper-table1.yaml"}
  writer:
    plugin: nav_writer
  metrics:
    plugin: metrics
connections:
  - sim.imu[0] -> raw_0.imu
  - sim.imu[0] -> calibrated_0.imu
  - sim.truth -> raw_0.init
  - sim.truth -> calibrated_0.init
  - sim.truth -> writer.nav
  - raw_0.nav -> writer.nav
  - calibrated_0.nav -> writer.nav
  - sim.truth -> metrics.truth
  - raw_0.nav -> metrics.nav
  - calibrated_0.nav -> metrics.nav
