# GPS + IMA, the three layers inside one `three_layer_engine` node (ThreeLayerEngine),
# closed loop; `--set nodes.three_layer.params.mode=faithful` for the faithful
# reading. Same numbers as the layered graph three_layer.yaml (tests/layers).
include: base.yaml
graph: paper-three-layer-engine
nodes:
  three_layer:
    plugin: three_layer_engine
    params: {imu_count: "${imus}", mode: closed_loop}
connections:
  - sim.truth -> three_layer.init
  - sim.gnss -> three_layer.gnss
  - sim.imu -> three_layer.imu
  - sim.truth -> metrics.truth
  - three_layer.nav -> metrics.nav
  - three_layer.nav -> writer.nav
