# expect: 5:13 unknown plugin 'sim_imu'
graph: unknown_plugin
nodes:
  sim:
    plugin: sim_imu
