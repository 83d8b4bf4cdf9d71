cmake_minimum_required(VERSION 3.25)
project(imanav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# Build-tree layout mirrors the install layout, so `imanav` finds its plugins
# relative to its own location in both: bin/imanav and lib/imanav/plugins/*.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(IMANAV_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/imanav/plugins)
set(IMANAV_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/imanav/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Speed without changing results (docs/performance.md): calls inside one of
# our shared libraries may be inlined (no symbol interposition), and the math
# functions need not set errno (nothing reads it), so sqrt is one instruction.
add_compile_options(-fno-semantic-interposition -fno-math-errno)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)

include(framework/cmake/ImanavPlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
