imanav_add_plugin(csv_replay SOURCES csv_replay_plugin.cpp replay_streams.cpp LIBS imanav::nav imanav::io)
