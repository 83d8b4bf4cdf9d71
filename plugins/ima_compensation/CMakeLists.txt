imanav_add_plugin(ima_compensation SOURCES ima_compensation_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
