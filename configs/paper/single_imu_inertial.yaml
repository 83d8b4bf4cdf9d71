# Single IMU, free inertial (baseline of issue #5): the paper's single IMU
# (1/5 noise variance, single_sim.yaml), Table 1 errors of IMU 0 calibrated
# out, strapdown only.
include: [base.yaml, single_sim.yaml]
graph: paper-single-imu-inertial
nodes:
  single_imu_inertial:
    plugin: strapdown
    params: {imu_index: 0, calibration: "builtin:calibration/paper-table1.yaml"}
connections:
  - sim.truth -> single_imu_inertial.init
  - sim_single.imu[0] -> single_imu_inertial.imu
  - sim.truth -> metrics.truth
  - single_imu_inertial.nav -> metrics.nav
  - single_imu_inertial.nav -> writer.nav
