# GPS + IMA, the three layers inside one `three_layer_engine` node (ThreeLayerEngine),
# closed loop; `--set nodes.three_layer.params.mode=faithful` for the faithful
# reading. Same numbers as the layered graph three_layer.yaml (tests/layers).
# GNSS gate (docs/fusion.md): the paper presets keep the gate as it was
# before issue #15, armed from the first fix and re-opened by raising the
# measured states' variances (gnss_gate_after_fixes: 0,
# gnss_gate_inflation: measured_states); the defaults arm it after 20 fixes
# and scale the whole covariance.
include: base.yaml
graph: paper-three-layer-engine
nodes:
  three_layer:
    plugin: three_layer_engine
    params: {calibration: "builtin:calibration/paper-table1.yaml", imu_count: "${imus}", mode: closed_loop, gnss_gate_after_fixes: 0, gnss_gate_inflation: measured_states, error_states: navigation, covariance_interval: 0}
connections:
  - sim.truth -> three_layer.init
  - sim.gnss -> three_layer.gnss
  - sim.imu -> three_layer.imu
  - sim.truth -> metrics.truth
  - three_layer.nav -> metrics.nav
  - three_layer.nav -> writer.nav
