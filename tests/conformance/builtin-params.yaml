# `imanav conformance --params` file of the ctest runs on the built-in
# plugins: parameters for plugins that cannot run on their defaults alone
# (keyed by plugin name). Relative paths resolve against this file's folder.
csv_replay:
  path: ../data/replay/dataset
# The ROS 2 sources subscribe to what tests/ros2/helpers/ros2_sample_publisher
# publishes (conformance_with_publisher.sh, a DDS domain of their own).
ros2_imu:
  topics: [/imanav_conformance/imu]
  qos: default
  durability: transient_local
ros2_navsatfix:
  topic: /imanav_conformance/fix
  qos: default
  durability: transient_local
