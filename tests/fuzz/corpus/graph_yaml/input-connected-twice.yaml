# expect: 10:5 is already connected
graph: input_twice
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
connections:
  - sim.imu[0] -> ins.imu
  - sim.imu[1] -> ins.imu
  - sim.truth -> ins.init
