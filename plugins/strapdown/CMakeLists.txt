imanav_add_plugin(strapdown SOURCES strapdown_plugin.cpp LIBS imanav::nav imanav::io sim_ima_calibration)
