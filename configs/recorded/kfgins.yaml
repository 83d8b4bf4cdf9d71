# A recording in KF-GINS text files (IMU increments in FRD, GNSS in NED;
# docs/data-formats.md "KF-GINS"), fused by the GPS-aided single IMU and
# written in KF-GINS's navresult format and imanav's CSV. With a KF-GINS
# configuration at hand, `imanav import kfgins kf-gins.yaml --out my.yaml`
# writes this pipeline with your values (docs/kfgins.md).
#   imanav run configs/recorded/kfgins.yaml --out out/run \
#     --set nodes.replay.params.path=/data/imu.txt --set nodes.replay.params.gnss_path=/data/gnss.txt \
#     --set vars.sow=456300
# Relative paths are taken from this file's folder.
graph: recorded-kfgins
vars: {sow: 0}  # GPS seconds of week that become t = 0 (KF-GINS starttime)
nodes:
  replay:
    plugin: csv_replay
    # The IMU rate comes from the data unless kfgins_imu_rate_hz (imudatarate) is given.
    params: {format: kfgins, path: imu.txt, gnss_path: gnss.txt, gnss_format: kfgins, epoch_s: "${sow}"}
  ins:
    plugin: single_imu_gps
    params:
      # Your IMU's noise (data-sheet units are accepted: deg/sqrt(h), deg/h, mGal, ...).
      noise: "builtin:calibration/mems-noise.yaml"
      noise_scale: 1.0
      # No calibration is applied unless named here (calibration: my-array.yaml).
      # The initial state: aligned on the data (a static start, then the GNSS
      # track), or give it: initialization: config, initial_latitude: 30.44 deg, ...
      initialization: align
  navresult: {plugin: nav_writer, params: {format: kfgins_nav, producer: ins, epoch_s: "${sow}"}}
  solution: {plugin: nav_writer}
connections:
  - replay.imu[0] -> ins.imu
  - replay.gnss -> ins.gnss
  - ins.nav -> navresult.nav
  - ins.nav -> solution.nav
