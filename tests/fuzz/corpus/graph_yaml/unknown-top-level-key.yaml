# expect: 3:1 unknown top-level key 'node'
graph: top_level
node:
  sim:
    plugin: sim_ima
