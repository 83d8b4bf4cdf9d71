# expect: 8:12 YAML syntax error
graph: yaml_syntax
nodes:
  sim:
    plugin: sim_ima
    params:
      imu_count: [5
connections: []
