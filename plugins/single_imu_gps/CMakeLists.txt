imanav_add_plugin(single_imu_gps SOURCES single_imu_gps_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
