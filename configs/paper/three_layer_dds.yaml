# The paper pipeline (three_layer.yaml) deployed over DDS: every local filter
# (layer 1) in a process of its own, lf_1 .. lf_4; the simulator, the
# mechanizations, layers 2 and 3 and the sinks in `main`. Nothing else
# changes: the connections that now cross processes go over Cyclone DDS on
# loopback (configs/dds/loopback.xml), and the run writes the same
# summary.json as the in-process run of this file (docs/distributed.md).
#   imanav launch configs/paper/three_layer_dds.yaml --out runs/dds
#   imanav run configs/paper/three_layer_dds.yaml --process lf_2 --out runs/dds   # one part by hand
#   imanav run configs/paper/three_layer_dds.yaml --out runs/inproc              # all in one process
include: three_layer.yaml
graph: paper-three-layer-dds
executor: {type: threaded}
nodes:
  local_{i+1}:
    process: "lf_{i+1}"
