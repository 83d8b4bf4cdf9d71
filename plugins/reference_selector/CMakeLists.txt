imanav_add_plugin(reference_selector SOURCES reference_selector_plugin.cpp LIBS imanav::nodes)
