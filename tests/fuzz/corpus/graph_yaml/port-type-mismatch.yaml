# expect: 11:5 port type mismatch
graph: port_type_mismatch
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
  out:
    plugin: nav_writer
connections:
  - sim.gnss -> ins.imu
  - sim.truth -> ins.init
  - ins.nav -> out.nav
