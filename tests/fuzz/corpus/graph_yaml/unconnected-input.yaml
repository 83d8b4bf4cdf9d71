# expect: 6:3 required input 'ins.imu'
graph: unconnected_input
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
  out:
    plugin: nav_writer
connections:
  - sim.truth -> ins.init
  - ins.nav -> out.nav
