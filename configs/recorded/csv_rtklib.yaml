# A recording as your own IMU CSV (columns, units and axes declared once in
# an options YAML, docs/data-formats.md "IMU CSV") with GNSS solutions in an
# RTKLIB .pos file, fused by the GPS-aided single IMU and written as RTKLIB
# .pos and imanav CSV.
#   imanav run configs/recorded/csv_rtklib.yaml --out out/run \
#     --set nodes.replay.params.path=/data/imu.yaml --set nodes.replay.params.gnss_path=/data/rover.pos
# Relative paths are taken from this file's folder.
graph: recorded-csv-rtklib
nodes:
  replay:
    plugin: csv_replay
    # The .pos times are absolute GPS time: t = 0 is the first record (or set gps_week and epoch_s).
    params: {format: imu_csv, path: imu.yaml, gnss_path: rover.pos, gnss_format: rtklib}
  ins:
    plugin: single_imu_gps
    params:
      noise: "builtin:calibration/mems-noise.yaml"
      noise_scale: 1.0
      initialization: align
  pos: {plugin: nav_writer, params: {format: rtklib_pos, producer: ins}}
  solution: {plugin: nav_writer}
connections:
  - replay.imu[0] -> ins.imu
  - replay.gnss -> ins.gnss
  - ins.nav -> pos.nav
  - ins.nav -> solution.nav
