# expect: 6:12 unknown variable 'imu'
graph: bad_count
vars: {imus: 5}
nodes:
  ins_{i}:
    count: ${imu - 1}
    plugin: strapdown
