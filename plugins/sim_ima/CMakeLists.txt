# The array calibration rule is shared with the strapdown plugin.
add_library(sim_ima_calibration STATIC array_calibration.cpp)
target_include_directories(sim_ima_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_ima_calibration PUBLIC imanav::nav)
imanav_add_plugin(sim_ima SOURCES sim_ima_plugin.cpp LIBS imanav::nav imanav::io sim_ima_calibration)
