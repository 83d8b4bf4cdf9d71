imanav_add_plugin(three_layer SOURCES three_layer_plugin.cpp LIBS imanav::fusion imanav::nav imanav::nodes)
