# expect: 7:18 out of range
graph: out_of_range
nodes:
  sim:
    plugin: sim_ima
    params:
      imu_count: 0
