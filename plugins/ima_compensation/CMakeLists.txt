imanav_add_plugin(ima_compensation SOURCES ima_compensation_plugin.cpp LIBS imanav::fusion imanav::nav imanav::io sim_ima_calibration)
target_include_directories(ima_compensation PRIVATE ${PROJECT_SOURCE_DIR}/plugins/three_layer ${PROJECT_SOURCE_DIR}/plugins/sim_ima)
