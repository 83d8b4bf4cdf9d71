# Array baseline: sensor-level virtual IMU + single GNSS/INS filter.
include: base.yaml
graph: paper-virtual-imu
nodes:
  virtual_imu:
    plugin: virtual_imu_gps
    params: {imu_count: "${imus}"}
connections:
  - sim.truth -> virtual_imu.init
  - sim.gnss -> virtual_imu.gnss
  - sim.imu -> virtual_imu.imu
  - sim.truth -> metrics.truth
  - virtual_imu.nav -> metrics.nav
  - virtual_imu.nav -> writer.nav
