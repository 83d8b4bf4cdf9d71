# expect: 7:18 expects an integer
graph: mistyped_parameter
nodes:
  sim:
    plugin: sim_ima
    params:
      imu_count: five
