imanav_add_plugin(gnss_outage SOURCES gnss_outage_plugin.cpp LIBS imanav::nodes)
