# expect: 9:16 windows needs start, end pairs
graph: semantic_parameter
nodes:
  sim:
    plugin: sim_ima
  metrics:
    plugin: metrics
    params:
      windows: [100, 130, 250]
connections:
  - sim.truth -> metrics.truth
  - sim.truth -> metrics.nav
