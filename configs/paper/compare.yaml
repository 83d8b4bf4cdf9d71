# Table 2 of Wang et al. 2020 on one simulated dataset: every pipeline into
# one metrics node (summary.json, one entry per producer = node id).
#   imanav run configs/paper/compare.yaml --out runs/cmp [--runs 3]
# The nodes are those of the single-pipeline files in this folder:
#   gps_only, single_imu_gps, single_imu_inertial, virtual_imu,
#   three_layer (layered, closed loop: ins_*, local_*, ima, three_layer),
#   three_layer_faithful and ima_uncompensated (both on the open-loop
#   mechanizations ol_ins_* and local filters ol_local_*).
# GNSS gate (docs/fusion.md): the paper presets keep the gate as it was
# before issue #15, armed from the first fix and re-opened by raising the
# measured states' variances (gnss_gate_after_fixes: 0,
# gnss_gate_inflation: measured_states); the defaults arm it after 20 fixes
# and scale the whole covariance.
include: [base.yaml, single_sim.yaml]
graph: paper-compare
nodes:
  gps_only: {plugin: gps_only}
  single_imu_gps:
    plugin: single_imu_gps
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_index: 0, noise: "builtin:calibration/mems-noise-fifth.yaml", noise_scale: 1.0, gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
  single_imu_inertial:
    plugin: strapdown
    params: {imu_index: 0, calibration: "builtin:calibration/paper-table1.yaml"}
  virtual_imu:
    plugin: virtual_imu_gps
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
  # Three-layer fusion, closed loop (three_layer.yaml).
  ins_{i}:
    plugin: strapdown
    count: "${imus}"
    params: {imu_index: "{i}", calibration: "builtin:calibration/paper-table1.yaml"}
  local_{i+1}:
    plugin: local_filter
    count: "${imus - 1}"
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_index: "{i+1}", error_states: navigation}
  reference:
    plugin: reference_selector
    params: {imu_count: "${imus}"}
  ima:
    plugin: ima_compensation
    params: {imu_count: "${imus}", switch_reference: true}
  three_layer:
    plugin: joint_filter
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", mode: closed_loop, gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
  # Open-loop mechanizations and layer 1 (three_layer_faithful.yaml, ima_uncompensated.yaml).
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
  faithful_ima:
    plugin: ima_compensation
    params: {imu_count: "${imus}", eq22: as_printed, offset: hold, fault_detection: false}
  three_layer_faithful:
    plugin: joint_filter
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", mode: faithful, error_states: navigation, covariance_interval: 0}
connections:
  - sim.gnss -> gps_only.gnss
  - sim.truth -> single_imu_gps.init
  - sim.gnss -> single_imu_gps.gnss
  - sim_single.imu[0] -> single_imu_gps.imu
  - sim.truth -> single_imu_inertial.init
  - sim_single.imu[0] -> single_imu_inertial.imu
  - sim.truth -> virtual_imu.init
  - sim.gnss -> virtual_imu.gnss
  - sim.imu -> virtual_imu.imu
  # three_layer
  - sim.truth -> ins_{i}.init
  - sim.imu[{i}] -> ins_{i}.imu
  - three_layer.feedback -> ins_{i}.reset
  - ins_{i}.nav -> ima.nav[{i}]
  - sim.truth -> local_{i+1}.init
  - sim.imu[{i+1}] -> local_{i+1}.imu
  - ins_{i+1}.nav -> local_{i+1}.nav
  - ins_{i}.nav -> reference.nav[{i}]
  - reference.reference -> local_{i+1}.reference
  - ima.reference -> reference.select
  - three_layer.feedback -> local_{i+1}.reset
  - local_{i+1}.local -> ima.local
  - sim.gnss -> ima.gnss
  - three_layer.feedback -> ima.reset
  - sim.truth -> three_layer.init
  - sim.gnss -> three_layer.gnss
  - sim.imu -> three_layer.imu
  - ima.ima -> three_layer.ima
  - ima.compensated -> three_layer.compensated
  # open loop: ima_uncompensated and three_layer_faithful
  - sim.truth -> ol_ins_{i}.init
  - sim.imu[{i}] -> ol_ins_{i}.imu
  - ol_ins_{i}.nav -> ima_uncompensated.nav[{i}]
  - ol_ins_{i}.nav -> faithful_ima.nav[{i}]
  - sim.truth -> ol_local_{i+1}.init
  - sim.imu[{i+1}] -> ol_local_{i+1}.imu
  - ol_ins_{i+1}.nav -> ol_local_{i+1}.nav
  - ol_ins_0.nav -> ol_local_{i+1}.reference
  - ol_local_{i+1}.local -> ima_uncompensated.local
  - ol_local_{i+1}.local -> faithful_ima.local
  - sim.gnss -> faithful_ima.gnss
  - sim.truth -> three_layer_faithful.init
  - sim.gnss -> three_layer_faithful.gnss
  - sim.imu -> three_layer_faithful.imu
  - faithful_ima.ima -> three_layer_faithful.ima
  - faithful_ima.compensated -> three_layer_faithful.compensated
  # results
  - sim.truth -> metrics.truth
  - gps_only.nav -> metrics.nav
  - single_imu_gps.nav -> metrics.nav
  - single_imu_inertial.nav -> metrics.nav
  - virtual_imu.nav -> metrics.nav
  - three_layer.nav -> metrics.nav
  - ima_uncompensated.ima -> metrics.nav
  - three_layer_faithful.nav -> metrics.nav
  - sim.truth -> writer.nav
  - gps_only.nav -> writer.nav
  - single_imu_gps.nav -> writer.nav
  - single_imu_inertial.nav -> writer.nav
  - virtual_imu.nav -> writer.nav
  - three_layer.nav -> writer.nav
  - ima_uncompensated.ima -> writer.nav
  - three_layer_faithful.nav -> writer.nav
