imanav_add_plugin(metrics SOURCES metrics_plugin.cpp pipeline_metrics.cpp truth_buffer.cpp LIBS imanav::nav imanav::nodes)
