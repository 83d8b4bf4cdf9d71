imanav_add_plugin(local_filter SOURCES local_filter_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
