# The graph behind `imanav sim`: the simulated IMU array, GNSS and truth
# saved as an imanav dataset folder. `imanav sim --seed 7 --imus 8 --out D`
# is `imanav run` of this file with the matching --set overrides, e.g.
#   imanav run configs/demo/sim-dataset.yaml --out D \
#     --set nodes.sim.params.seed=7 --set nodes.sim.params.imu_count=8
# (the dataset then lands in D/dataset).
graph: sim-dataset
nodes:
  sim:
    plugin: sim_ima
    params: {motion: "builtin:motion/paper-flight.yaml", imu_count: 5, seed: 1}
  writer:
    plugin: dataset_writer
    params: {dir: dataset}
connections:
  - sim.imu -> writer.imu
  - sim.gnss -> writer.gnss
  - sim.truth_imu -> writer.truth_imu
  - sim.truth -> writer.truth
