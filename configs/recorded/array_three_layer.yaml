# A recorded IMU array (an imanav dataset folder: imu_0.csv .. imu_N.csv,
# gnss.csv, meta.yaml; docs/data-formats.md) through the three layers of
# Wang et al. 2020 as separate nodes, without truth: the joint filter aligns
# itself on the array's mean sample and the fixes, starts every node from
# that state (its `feedback`, flagged initial_state) and estimates the
# array's common biases (error_states: biases), which go to every IMU on
# `correction`; layer 1 estimates each IMU's bias relative to the reference.
# The same numbers as three_layer_engine with initialization: align.
#   imanav run configs/recorded/array_three_layer.yaml --out out/array \
#     --set nodes.replay.params.path=/data/array --set vars.imus=8
# Put the local filters in their own processes with `process:` keys as in
# configs/paper/three_layer_dds.yaml.
graph: recorded-array-three-layer
vars: {imus: 5}
nodes:
  replay:
    plugin: csv_replay
    params: {format: dataset, path: array, imu_count: "${imus}"}
  ins_{i}:
    plugin: strapdown
    count: "${imus}"
    params: {imu_index: "{i}"}
  local_{i+1}:
    plugin: local_filter
    count: "${imus - 1}"
    params: {imu_index: "{i+1}", noise: "builtin:calibration/mems-noise.yaml", error_states: biases}
  reference:
    plugin: reference_selector
    params: {imu_count: "${imus}"}
  ima:
    plugin: ima_compensation
    params: {imu_count: "${imus}", switch_reference: true}
  three_layer:
    plugin: joint_filter
    params: {imu_count: "${imus}", noise: "builtin:calibration/mems-noise.yaml", initialization: align, error_states: biases}
  solution: {plugin: nav_writer, params: {producer: three_layer}}
connections:
  - replay.imu[{i}] -> ins_{i}.imu
  - three_layer.feedback -> ins_{i}.reset
  - three_layer.correction -> ins_{i}.correction
  - ins_{i}.nav -> ima.nav[{i}]
  - replay.imu[{i+1}] -> local_{i+1}.imu
  - ins_{i+1}.nav -> local_{i+1}.nav
  - ins_{i}.nav -> reference.nav[{i}]
  - reference.reference -> local_{i+1}.reference
  - ima.reference -> reference.select
  - three_layer.feedback -> local_{i+1}.reset
  - three_layer.correction -> local_{i+1}.correction
  - local_{i+1}.local -> ima.local
  - replay.gnss -> ima.gnss
  - three_layer.feedback -> ima.reset
  - replay.gnss -> three_layer.gnss
  - replay.imu -> three_layer.imu
  - ima.ima -> three_layer.ima
  - ima.compensated -> three_layer.compensated
  - three_layer.nav -> solution.nav
