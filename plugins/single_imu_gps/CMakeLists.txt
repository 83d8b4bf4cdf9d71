imanav_add_plugin(single_imu_gps SOURCES single_imu_gps_plugin.cpp LIBS imanav::fusion imanav::nav imanav::io sim_ima_calibration)
target_include_directories(single_imu_gps PRIVATE ${PROJECT_SOURCE_DIR}/plugins/three_layer ${PROJECT_SOURCE_DIR}/plugins/sim_ima)
