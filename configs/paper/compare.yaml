# Table 2 of Wang et al. 2020 on one simulated dataset: every pipeline into
# one metrics node (summary.json, one entry per producer = node id).
#   imanav run configs/paper/compare.yaml --out runs/cmp [--runs 3]
# The pipeline nodes are those of the single-pipeline files in this folder.
include: [base.yaml, single_sim.yaml]
graph: paper-compare
nodes:
  gps_only: {plugin: gps_only}
  single_imu_gps:
    plugin: single_imu_gps
    params: {imu_index: 0, noise: "builtin:calibration/mems-noise-fifth.yaml", noise_scale: 1.0}
  three_layer:
    plugin: three_layer
    params: {imu_count: "${imus}", mode: closed_loop}
  three_layer_faithful:
    plugin: three_layer
    # The paper has no fault detection (sec. IV, future work); in open loop the
    # relative errors grow until the NIS test excludes healthy IMUs
    # (docs/layers.md), so it is off for the literal reading.
    params: {imu_count: "${imus}", mode: faithful, fault_detection: false}
  virtual_imu:
    plugin: virtual_imu_gps
    params: {imu_count: "${imus}"}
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
  - sim.truth -> writer.nav
  - gps_only.nav -> writer.nav
  - single_imu_gps.nav -> writer.nav
  - three_layer.nav -> writer.nav
  - three_layer_faithful.nav -> writer.nav
  - virtual_imu.nav -> writer.nav
