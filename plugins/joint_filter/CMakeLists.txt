imanav_add_plugin(joint_filter SOURCES joint_filter_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
