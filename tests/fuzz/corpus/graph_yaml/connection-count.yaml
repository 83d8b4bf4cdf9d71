# expect: 10:54 count of connection 'sim.imu[{i}] -> ins_{i}.imu' must be a whole number from 1 to 4096
graph: connection_count
vars: {imus: 2}
nodes:
  sim: {plugin: sim_ima, params: {imu_count: "${imus}", duration: 1}}
  ins_{i}:
    count: ${imus}
    plugin: strapdown
connections:
  - {from: "sim.imu[{i}]", to: "ins_{i}.imu", count: 100000000}
