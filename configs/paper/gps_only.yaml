# GPS alone (Table 2, "GPS").  imanav run configs/paper/gps_only.yaml --out runs/gps
include: base.yaml
graph: paper-gps-only
nodes:
  gps_only: {plugin: gps_only}
connections:
  - sim.gnss -> gps_only.gnss
  - sim.truth -> metrics.truth
  - gps_only.nav -> metrics.nav
  - gps_only.nav -> writer.nav
