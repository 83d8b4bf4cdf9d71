imanav_add_plugin(joint_filter SOURCES joint_filter_plugin.cpp LIBS imanav::fusion imanav::nav imanav::io sim_ima_calibration)
target_include_directories(joint_filter PRIVATE ${PROJECT_SOURCE_DIR}/plugins/three_layer ${PROJECT_SOURCE_DIR}/plugins/sim_ima)
