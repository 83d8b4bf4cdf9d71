# GPS + IMA, three-layer fusion, closed-loop interpretation (Table 2, "IMA/GPS").
include: base.yaml
graph: paper-three-layer
nodes:
  three_layer:
    plugin: three_layer
    params: {imu_count: "${imus}", mode: closed_loop}
connections:
  - sim.truth -> three_layer.init
  - sim.gnss -> three_layer.gnss
  - sim.imu -> three_layer.imu
  - sim.truth -> metrics.truth
  - three_layer.nav -> metrics.nav
  - three_layer.nav -> writer.nav
