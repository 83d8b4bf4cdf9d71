include(Catch)

add_subdirectory(plugins)

add_library(imanav_catch_main OBJECT catch_main.cpp)
target_link_libraries(imanav_catch_main PUBLIC Catch2::Catch2)

# One Catch2 executable per area; every TEST_CASE becomes a ctest test.
function(imanav_add_test_area area)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${area} ${sources} $<TARGET_OBJECTS:imanav_catch_main>)
  target_link_libraries(test_${area} PRIVATE Catch2::Catch2 ${ARG_LIBS})
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${area} PRIVATE
    IMANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMANAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(test_${area}
    TEST_PREFIX "${area}: "
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES TIMEOUT 600)
endfunction()

# Counts heap allocations (operator new and malloc) in the hot-path tests.
add_library(imanav_alloc_counter OBJECT alloc_counter.cpp)

imanav_add_test_area(nav LIBS imanav::nav imanav::io)
target_sources(test_nav PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
imanav_add_test_area(io LIBS imanav::io)
imanav_add_test_area(filters LIBS imanav::filters)
target_sources(test_filters PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
imanav_add_test_area(runtime LIBS imanav::core imanav::nav)
add_test(NAME plugins_doc_current
  COMMAND ${CMAKE_COMMAND} -DIMANAV=$<TARGET_FILE:imanav> -DDOC=${PROJECT_SOURCE_DIR}/docs/plugins.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plugins_doc.cmake)

add_test(NAME plots_from_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots_check.sh $<TARGET_FILE:imanav> ${CMAKE_BINARY_DIR}/plots-check)

add_test(NAME bench_json COMMAND imanav bench --imus 3 --duration 5 --json)
set_tests_properties(bench_json PROPERTIES
  PASS_REGULAR_EXPRESSION "^\\{\"imus\": 3, \"wall_s\": [0-9.]+, \"real_time_factor\": [0-9.]+")

# Hand-over costs (docs/performance.md): threads, then DDS between two processes by phase.
add_test(NAME bench_handover_json
  COMMAND imanav bench --handover --imus 3 --duration 2 --count 50 --rate 500 --burst 500 --json)
set_tests_properties(bench_handover_json PROPERTIES
  PASS_REGULAR_EXPRESSION "^\\{\"handover\": \"threads\", \"imus\": 3, \"messages\": [1-9][0-9]*, .*\\{\"handover\": \"dds\", \"type\": \"imu\", \"bytes\": [0-9]+, \"encode_us\": [0-9.]+, .*\"type\": \"nav\".*\"type\": \"error_state\", .*\"take_us\": [0-9.]+, \"latency_p50_us\": [0-9.]+"
  TIMEOUT 300)

add_test(NAME out_of_tree_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/out-of-tree)
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 600)

if(TARGET test_runtime)
  add_dependencies(test_runtime ${IMANAV_TEST_PLUGINS} imanav imanav_builtin_plugins)
  target_compile_definitions(test_runtime PRIVATE
    IMANAV_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
    IMANAV_BUILTIN_PLUGIN_DIR="${IMANAV_PLUGIN_OUTPUT_DIR}")
endif()
imanav_add_test_area(fusion LIBS imanav::fusion imanav::nodes imanav::io imanav::core)
if(TARGET test_fusion)
  # The estimators are made as every node makes them: filter plugins by name.
  add_dependencies(test_fusion ukf ekf ckf srukf)
  target_sources(test_fusion PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
  target_compile_definitions(test_fusion PRIVATE IMANAV_BUILTIN_PLUGIN_DIR="${IMANAV_PLUGIN_OUTPUT_DIR}")
endif()
add_subdirectory(conformance)
imanav_add_test_area(calibration LIBS imanav::calibration imanav::io)
add_test(NAME calibration_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibration/cli_check.sh $<TARGET_FILE:imanav> ${CMAKE_BINARY_DIR}/calibration-cli)

imanav_add_test_area(sources LIBS imanav::core imanav::io)
if(TARGET test_sources)
  add_dependencies(test_sources imanav imanav_builtin_plugins)
  target_sources(test_sources PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
  target_compile_definitions(test_sources PRIVATE IMANAV_BUILTIN_PLUGIN_DIR="${IMANAV_PLUGIN_OUTPUT_DIR}")
endif()

imanav_add_test_area(layers LIBS imanav::core imanav::io)
if(TARGET test_layers)
  add_dependencies(test_layers imanav imanav_builtin_plugins)
  target_sources(test_layers PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
  target_compile_definitions(test_layers PRIVATE IMANAV_BUILTIN_PLUGIN_DIR="${IMANAV_PLUGIN_OUTPUT_DIR}")
endif()

imanav_add_test_area(dds LIBS imanav::dds imanav::core)
target_sources(test_dds PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
# ROS 2 on the wire (docs/ros2.md): message layouts, names, QoS; tests "ros2: ...".
imanav_add_test_area(ros2 LIBS imanav::ros2 imanav::dds imanav::io)
if(TARGET test_ros2)
  add_dependencies(test_ros2 imanav imanav_builtin_plugins)
  target_sources(test_ros2 PRIVATE $<TARGET_OBJECTS:imanav_alloc_counter>)
endif()
# The publisher of the ROS 2 sources' conformance runs (tests/conformance).
add_executable(ros2_sample_publisher ros2/helpers/ros2_sample_publisher.cpp)
target_link_libraries(ros2_sample_publisher PRIVATE imanav::ros2)
set_target_properties(ros2_sample_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ros2)
# Fast DDS interoperability (docs/ros2.md, "Fast DDS interop"): the peer
# program and its tests are built when Fast DDS 2.x is installed (Debian:
# libfastrtps-dev, libfastcdr-dev; tools/run-tests.sh installs them).
find_package(fastrtps 2 QUIET)
if(TARGET test_ros2 AND fastrtps_FOUND)
  add_executable(ros2_fastdds_peer ros2/fastdds/ros2_fastdds_peer.cpp ros2/fastdds/ros2_types.cpp)
  target_link_libraries(ros2_fastdds_peer PRIVATE fastrtps fastcdr imanav::io)
  set_target_properties(ros2_fastdds_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ros2)
  target_sources(test_ros2 PRIVATE ros2/fastdds/test_fastdds_interop.cpp)
  add_dependencies(test_ros2 ros2_fastdds_peer)
  target_compile_definitions(test_ros2 PRIVATE IMANAV_FASTDDS_PEER="$<TARGET_FILE:ros2_fastdds_peer>")
  message(STATUS "imanav: Fast DDS ${fastrtps_VERSION} found: the ROS 2 Fast DDS interop tests are built")
else()
  message(STATUS "imanav: Fast DDS not found (libfastrtps-dev): no ROS 2 Fast DDS interop tests")
endif()
if(TARGET test_dds)
  # A second process for the multi-process tests.
  add_executable(dds_echo dds/helpers/dds_echo.cpp)
  target_link_libraries(dds_echo PRIVATE imanav::dds imanav::core)
  set_target_properties(dds_echo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/dds)
  add_dependencies(test_dds dds_echo)
  target_compile_definitions(test_dds PRIVATE IMANAV_DDS_ECHO="$<TARGET_FILE:dds_echo>")
endif()

# Split graphs over DDS (docs/distributed.md): `imanav launch` end to end.
imanav_add_test_area(deploy LIBS imanav::core)
if(TARGET test_deploy)
  add_dependencies(test_deploy imanav imanav_builtin_plugins test_ticker test_mixer test_recorder)
  # A rogue participant (docs/reliability.md): writes on an imanav topic what
  # no imanav writer would; also driven by tools/dds-chaos.py.
  find_package(CycloneDDS 0.10 REQUIRED)
  add_executable(dds_rogue deploy/helpers/dds_rogue.cpp)
  target_link_libraries(dds_rogue PRIVATE imanav::dds CycloneDDS::ddsc)
  target_include_directories(dds_rogue PRIVATE ${PROJECT_SOURCE_DIR}/framework/src/dds)
  set_target_properties(dds_rogue PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/deploy)
  add_dependencies(test_deploy dds_rogue)
  target_compile_definitions(test_deploy PRIVATE IMANAV_DDS_ROGUE="$<TARGET_FILE:dds_rogue>")
  # The reliability tools on a small scale (their full runs: docs/reliability.md).
  add_test(NAME dds_chaos_tool
    COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/dds-chaos.py --trials 1 --duration 20 --events 2 --seed 3
            --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/dds-chaos-check)
  set_tests_properties(dds_chaos_tool PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "1 of 1 trials passed")
endif()
# The tool on 6 minutes of flight: its outputs check. Its memory check needs
# a run that outlasts the simulator's start-up by far (the 10-hour soak,
# docs/reliability.md), so it is not asserted here.
add_test(NAME soak_tool
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/soak.py --hours 0.1 --first 0.2 --report 100
          --rss-tolerance 100 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/soak-check)
set_tests_properties(soak_tool PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "soak: passed")
add_test(NAME mutation_probe_tool
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/mutation-probe.py --cases yaml=30,dataset=10,kfgins=10,csv_rtklib=10,calibration=5
          --jobs 1 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/mutation-probe-check)
set_tests_properties(mutation_probe_tool PROPERTIES TIMEOUT 600)

# Fuzz targets and their corpus replays (tests/fuzz).
add_subdirectory(fuzz)
