# expect: 11:5 unknown output port 'imus'
graph: unknown_port
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
  out:
    plugin: nav_writer
connections:
  - sim.imus[0] -> ins.imu
  - sim.truth -> ins.init
  - ins.nav -> out.nav
