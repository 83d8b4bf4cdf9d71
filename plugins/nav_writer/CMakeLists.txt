imanav_add_plugin(nav_writer
  SOURCES nav_writer_plugin.cpp csv_nav_file.cpp one_record_per_time.cpp kfgins_nav_file.cpp rtklib_pos_file.cpp
  LIBS imanav::nav imanav::io imanav::nodes)
