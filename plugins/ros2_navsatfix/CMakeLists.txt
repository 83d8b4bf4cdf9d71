imanav_add_plugin(ros2_navsatfix SOURCES ros2_navsatfix_plugin.cpp LIBS imanav::ros2)
