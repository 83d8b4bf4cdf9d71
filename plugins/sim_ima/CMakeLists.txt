imanav_add_plugin(sim_ima SOURCES sim_ima_plugin.cpp LIBS imanav::nav imanav::io imanav::nodes)
