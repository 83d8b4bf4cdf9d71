# `imanav conformance --params` file of the ctest runs on the built-in
# plugins: parameters for plugins that cannot run on their defaults alone
# (keyed by plugin name). Relative paths resolve against this file's folder.
csv_replay:
  path: ../data/replay/dataset
