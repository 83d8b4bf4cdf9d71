# expect: 7:7 unknown parameter 'imu_cuont'
graph: unknown_parameter
nodes:
  sim:
    plugin: sim_ima
    params:
      imu_cuont: 5
