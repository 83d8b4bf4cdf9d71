# expect: 9:5 channel index 7 is out of range
graph: channel_range
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
connections:
  - sim.imu[7] -> ins.imu
  - sim.truth -> ins.init
