imanav_add_plugin(gps_only SOURCES gps_only_plugin.cpp LIBS imanav::fusion imanav::nav)
