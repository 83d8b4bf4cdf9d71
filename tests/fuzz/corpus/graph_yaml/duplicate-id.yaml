# expect: 8:3 duplicate node id 'ins'
graph: duplicate_id
nodes:
  sim:
    plugin: sim_ima
  ins:
    plugin: strapdown
  ins:
    plugin: strapdown
