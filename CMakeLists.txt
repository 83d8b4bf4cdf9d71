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
# Wider vectors, same results (docs/performance.md): with AVX2 the compiler's
# loops run over 4 doubles instead of SSE2's 2. Without FMA (a fused
# multiply-add rounds once instead of twice), so every operation rounds as
# in the baseline x86-64 build. AUTO enables it when the build machine has
# AVX2; OFF builds binaries for any x86-64 CPU.
set(IMANAV_AVX2 AUTO CACHE STRING "AVX2 code (no FMA): AUTO (if this machine has AVX2), ON or OFF")
set_property(CACHE IMANAV_AVX2 PROPERTY STRINGS AUTO ON OFF)
set(imanav_use_avx2 OFF)
if(IMANAV_AVX2 STREQUAL "ON")
  set(imanav_use_avx2 ON)
elseif(IMANAV_AVX2 STREQUAL "AUTO" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  try_run(imanav_avx2_run imanav_avx2_compiled ${CMAKE_BINARY_DIR}/avx2-check
          ${PROJECT_SOURCE_DIR}/framework/cmake/avx2_check.cpp)
  if(imanav_avx2_compiled AND imanav_avx2_run EQUAL 0)
    set(imanav_use_avx2 ON)
  endif()
elseif(NOT IMANAV_AVX2 STREQUAL "OFF" AND NOT IMANAV_AVX2 STREQUAL "AUTO")
  message(FATAL_ERROR "IMANAV_AVX2 must be AUTO, ON or OFF (is '${IMANAV_AVX2}')")
endif()
if(imanav_use_avx2)
  add_compile_options(-mavx2 -mno-fma -ffp-contract=off)
  add_compile_definitions(IMANAV_BUILT_WITH_AVX2=1)
endif()
message(STATUS "imanav: AVX2 code ${imanav_use_avx2} (IMANAV_AVX2=${IMANAV_AVX2})")
include(framework/cmake/Sanitizers.cmake)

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
