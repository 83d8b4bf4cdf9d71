imanav_add_plugin(ros2_publisher SOURCES ros2_publisher_plugin.cpp LIBS imanav::ros2 imanav::nav)
