# The three-layer fusion read literally (open loop, docs/paper-mapping.md).
include: base.yaml
graph: paper-three-layer-faithful
nodes:
  three_layer_faithful:
    plugin: three_layer
    # The paper has no fault detection (sec. IV, future work); in open loop the
    # relative errors grow until the NIS test excludes healthy IMUs
    # (docs/layers.md), so it is off for the literal reading.
    params: {imu_count: "${imus}", mode: faithful, fault_detection: false}
connections:
  - sim.truth -> three_layer_faithful.init
  - sim.gnss -> three_layer_faithful.gnss
  - sim.imu -> three_layer_faithful.imu
  - sim.truth -> metrics.truth
  - three_layer_faithful.nav -> metrics.nav
  - three_layer_faithful.nav -> writer.nav
