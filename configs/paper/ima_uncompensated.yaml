# IMA without GPS compensation (baseline of issue #5): layer 1 and the eq. (22)
# array fusion (centroid reading) of the open-loop mechanizations, no GNSS.
include: base.yaml
graph: paper-ima-uncompensated
nodes:
  ol_ins_{i}:
    plugin: strapdown
    count: "${imus}"
    params: {imu_index: "{i}", calibration: "builtin:calibration/paper-table1.yaml"}
  ol_local_{i+1}:
    plugin: local_filter
    count: "${imus - 1}"
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_index: "{i+1}", error_states: navigation}
  ima_uncompensated:
    plugin: ima_compensation
    # Open loop like the faithful reading: no fault detection (see there).
    params: {imu_count: "${imus}", fault_detection: false}
connections:
  - sim.truth -> ol_ins_{i}.init
  - sim.imu[{i}] -> ol_ins_{i}.imu
  - ol_ins_{i}.nav -> ima_uncompensated.nav[{i}]
  - sim.truth -> ol_local_{i+1}.init
  - sim.imu[{i+1}] -> ol_local_{i+1}.imu
  - ol_ins_{i+1}.nav -> ol_local_{i+1}.nav
  - ol_ins_0.nav -> ol_local_{i+1}.reference
  - ol_local_{i+1}.local -> ima_uncompensated.local
  - sim.truth -> metrics.truth
  - ima_uncompensated.ima -> metrics.nav
  - ima_uncompensated.ima -> writer.nav
