# expect: 8:3 duplicate node id 'ins_1'
graph: duplicate_replica_id
nodes:
  ins_{i}:
    plugin: strapdown
    count: 3
    params: {imu_index: "{i}"}
  ins_1:
    plugin: strapdown
