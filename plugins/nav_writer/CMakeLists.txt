imanav_add_plugin(nav_writer SOURCES nav_writer_plugin.cpp LIBS imanav::nav imanav::io)
