imanav_add_plugin(ekf SOURCES ekf_plugin.cpp LIBS imanav::filters)
