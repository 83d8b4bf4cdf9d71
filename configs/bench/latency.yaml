# Latency of the paper pipeline in one process, paced in real time at 100 Hz:
# from the instant an IMU epoch is due at the simulator to the arrival of the
# fused solution of that epoch (plugins/latency_probe, DIR/latency.json).
#   imanav run configs/bench/latency.yaml --out runs/lat --set vars.duration=60
include: ../paper/three_layer.yaml
graph: bench-latency
executor: {type: threaded, realtime: true, speed: 1.0}
nodes:
  probe: {plugin: latency_probe}
connections:
  - three_layer.nav -> probe.nav
