imanav_add_plugin(ukf SOURCES ukf_plugin.cpp LIBS imanav::filters)
