# expect: 4:3 missing required parameter 'path'
graph: missing_parameter
nodes:
  replay:
    plugin: csv_replay
