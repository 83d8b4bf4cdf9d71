imanav_add_plugin(virtual_imu_gps SOURCES virtual_imu_gps_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
