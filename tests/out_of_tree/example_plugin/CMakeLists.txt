# A third-party plugin built against an installed imanav:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<imanav prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(example_speed_monitor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(imanav 0.1 REQUIRED)
imanav_add_plugin(example_speed_monitor SOURCES speed_monitor.cpp
  LIBS imanav::nodes OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins NO_INSTALL)
