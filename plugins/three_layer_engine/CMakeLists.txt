imanav_add_plugin(three_layer_engine SOURCES three_layer_engine_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
