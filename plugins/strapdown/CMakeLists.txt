imanav_add_plugin(strapdown SOURCES strapdown_plugin.cpp LIBS imanav::nav imanav::nodes)
