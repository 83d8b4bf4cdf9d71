imanav_add_plugin(three_layer SOURCES three_layer_plugin.cpp LIBS imanav::fusion imanav::nav imanav::io sim_ima_calibration)
target_include_directories(three_layer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/plugins/sim_ima)
