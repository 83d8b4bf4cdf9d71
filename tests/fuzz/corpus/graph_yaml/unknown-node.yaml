# expect: 9:5 connection names unknown node 'inss'
graph: unknown_node
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
connections:
  - sim.imu[0] -> inss.imu
