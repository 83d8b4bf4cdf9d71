# The same latency with every local filter in its own process over DDS
# (configs/paper/three_layer_dds.yaml); the probe runs in `main`, with the
# simulator, so both ends of the measurement use one clock.
#   imanav launch configs/bench/latency_dds.yaml --out runs/lat-dds --set vars.duration=60
include: ../paper/three_layer_dds.yaml
graph: bench-latency-dds
executor: {type: threaded, realtime: true, speed: 1.0}
nodes:
  probe: {plugin: latency_probe}
connections:
  - three_layer.nav -> probe.nav
