# expect: 7:16 cannot read '100 m'
graph: wrong_unit
nodes:
  sim:
    plugin: sim_ima
    params:
      rate_hz: 100 m
