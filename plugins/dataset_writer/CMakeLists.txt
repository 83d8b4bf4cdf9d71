imanav_add_plugin(dataset_writer SOURCES dataset_writer_plugin.cpp LIBS imanav::nav imanav::io imanav::nodes)
