# The three-layer fusion, faithful reading (docs/paper-mapping.md), as layer
# nodes: open loop (no feedback), eq. (22) over s != reference, the eq. (21)
# offset held between fixes (eq. 23), 6-state joint filter (eq. 24).
# The paper has no fault detection (sec. IV, future work); in open loop the
# relative errors grow until the NIS test excludes healthy IMUs
# (docs/layers.md), so it is off for the faithful reading.
include: base.yaml
graph: paper-three-layer-faithful
nodes:
  ol_ins_{i}:
    plugin: strapdown
    count: "${imus}"
    params: {imu_index: "{i}", calibration: "builtin:calibration/paper-table1.yaml"}
  ol_local_{i+1}:
    plugin: local_filter
    count: "${imus - 1}"
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_index: "{i+1}", error_states: navigation}
  faithful_ima:
    plugin: ima_compensation
    params: {imu_count: "${imus}", eq22: as_printed, offset: hold, fault_detection: false}
  three_layer_faithful:
    plugin: joint_filter
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", mode: faithful, error_states: navigation, covariance_interval: 0}
connections:
  - sim.truth -> ol_ins_{i}.init
  - sim.imu[{i}] -> ol_ins_{i}.imu
  - ol_ins_{i}.nav -> faithful_ima.nav[{i}]
  - sim.truth -> ol_local_{i+1}.init
  - sim.imu[{i+1}] -> ol_local_{i+1}.imu
  - ol_ins_{i+1}.nav -> ol_local_{i+1}.nav
  - ol_ins_0.nav -> ol_local_{i+1}.reference
  - ol_local_{i+1}.local -> faithful_ima.local
  - sim.gnss -> faithful_ima.gnss
  - sim.truth -> three_layer_faithful.init
  - sim.gnss -> three_layer_faithful.gnss
  - sim.imu -> three_layer_faithful.imu
  - faithful_ima.ima -> three_layer_faithful.ima
  - faithful_ima.compensated -> three_layer_faithful.compensated
  - sim.truth -> metrics.truth
  - three_layer_faithful.nav -> metrics.nav
  - three_layer_faithful.nav -> writer.nav
