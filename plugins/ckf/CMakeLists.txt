imanav_add_plugin(ckf SOURCES ckf_plugin.cpp LIBS imanav::filters)
