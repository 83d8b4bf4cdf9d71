# Shared base of the paper comparison (Wang et al. 2020, Table 2): one
# simulated dataset (the paper flight, 5-IMU array with Table 1 errors and
# MEMS noise, 1 Hz GNSS), the metrics sink (eq. 29: 3-D velocity error,
# horizontal position error) and a CSV writer. Not runnable alone: every
# pipeline file includes it (connections of included files add up).
graph: paper
# duration: seconds of the 600 s paper flight (e.g. --set vars.duration=60).
vars: {seed: 1, imus: 5, duration: 600}
nodes:
  sim:
    plugin: sim_ima
    params: {imu_count: "${imus}", seed: "${seed}", duration: "${duration}"}
  metrics: {plugin: metrics}
  writer: {plugin: nav_writer}
