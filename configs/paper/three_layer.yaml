# GPS + IMA (Table 2, "IMA/GPS"): the three layers of Fig. 2 as separate
# nodes, closed-loop interpretation (docs/paper-mapping.md):
#   ins_{i}      strapdown of IMU i (calibrated, eq. 1 inverted)
#   reference    the reference IMU's solution for layer 1 (IMU 0 until layer 2
#                isolates it and switches to another)
#   local_{s}    layer 1, local filter of IMU s against the reference IMU
#   ima          layer 2, eqs. (21)-(23)
#   three_layer  layer 3, joint filter, eqs. (24)-(28); its `feedback`
#                re-centres every mechanization and local filter.
# The same numbers as the single-node engine (three_layer_engine.yaml).
# Filters: --set "nodes.local_{i+1}.params.filter=ekf" --set nodes.three_layer.params.filter=ekf
# GNSS gate (docs/fusion.md): the paper presets keep the gate as it was
# before issue #15, armed from the first fix and re-opened by raising the
# measured states' variances (gnss_gate_after_fixes: 0,
# gnss_gate_inflation: measured_states); the defaults arm it after 20 fixes
# and scale the whole covariance.
include: base.yaml
graph: paper-three-layer
nodes:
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
connections:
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
  - sim.truth -> metrics.truth
  - three_layer.nav -> metrics.nav
  - three_layer.nav -> writer.nav
