imanav_add_plugin(ros2_imu SOURCES ros2_imu_plugin.cpp LIBS imanav::ros2)
