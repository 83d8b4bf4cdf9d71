# expect: 14:5 the graph has a cycle
graph: cycle
nodes:
  sim:
    plugin: sim_ima
  a:
    plugin: strapdown
  b:
    plugin: strapdown
    params: {imu_index: 1}
connections:
  - sim.imu[0] -> a.imu
  - sim.imu[1] -> b.imu
  - a.nav -> b.init
  - b.nav -> a.init
