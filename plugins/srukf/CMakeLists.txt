imanav_add_plugin(srukf SOURCES srukf_plugin.cpp LIBS imanav::filters)
