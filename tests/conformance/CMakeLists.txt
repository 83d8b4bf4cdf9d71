# The plugin conformance kit: Catch2 tests of the library, one ctest per
# built-in plugin (`imanav conformance <plugin>`), and CLI tests showing that
# it fails on deliberately non-conforming plugins and on a non-plugin.
set(TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins)

file(GLOB conformance_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_conformance ${conformance_test_sources} $<TARGET_OBJECTS:imanav_catch_main>)
target_link_libraries(test_conformance PRIVATE Catch2::Catch2 imanav::conformance)
target_compile_definitions(test_conformance PRIVATE
  IMANAV_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
  IMANAV_BUILTIN_PLUGIN_DIR="${IMANAV_PLUGIN_OUTPUT_DIR}")
add_dependencies(test_conformance ${IMANAV_TEST_PLUGINS} ${IMANAV_BAD_TEST_PLUGINS} imanav imanav_builtin_plugins)
catch_discover_tests(test_conformance
  TEST_PREFIX "conformance: "
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  PROPERTIES TIMEOUT 120)

# Every folder of plugins/ is a built-in plugin of the same name; those that
# cannot run on their defaults get parameters from builtin-params.yaml.
file(GLOB builtin_plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugins/*)
list(SORT builtin_plugin_dirs)
foreach(dir ${builtin_plugin_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(plugin ${dir} NAME)
    if(plugin STREQUAL "ros2_imu" OR plugin STREQUAL "ros2_navsatfix")
      # A ROS 2 source needs a publisher: ros2_sample_publisher feeds both
      # runs of the kit, in a DDS domain of each test's own.
      if(plugin STREQUAL "ros2_imu")
        set(ros2_args 221 imu /imanav_conformance/imu)
      else()
        set(ros2_args 222 fix /imanav_conformance/fix)
      endif()
      list(GET ros2_args 0 ros2_domain)
      list(GET ros2_args 1 ros2_kind)
      list(GET ros2_args 2 ros2_topic)
      add_test(NAME conformance.${plugin}
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/ros2/conformance_with_publisher.sh $<TARGET_FILE:imanav>
                $<TARGET_FILE:ros2_sample_publisher> ${ros2_domain} ${plugin}
                ${CMAKE_CURRENT_SOURCE_DIR}/builtin-params.yaml ${ros2_kind} ${ros2_topic})
    else()
      add_test(NAME conformance.${plugin}
        COMMAND imanav conformance ${plugin} --params ${CMAKE_CURRENT_SOURCE_DIR}/builtin-params.yaml)
    endif()
    set_tests_properties(conformance.${plugin} PROPERTIES TIMEOUT 120)
  endif()
endforeach()

# imanav_expect(NAME EXIT CODE REGEX ARGS...): `imanav ARGS` exits with CODE
# and prints a line matching REGEX.
function(imanav_expect name code regex)
  add_test(NAME conformance.cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} -DEXPECT_REGEX=${regex}
            "-DCOMMAND=$<TARGET_FILE:imanav>;${ARGN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(conformance.cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

set(bad ${TEST_PLUGIN_DIR}/nonconforming)
imanav_expect(not_a_plugin 1 "FAIL libtest_not_a_plugin.so loads .*not an imanav plugin"
  conformance ${TEST_PLUGIN_DIR}/broken/libtest_not_a_plugin.so)
imanav_expect(missing_file 1 "FAIL .* loads .*does not exist" conformance ${bad}/libimanav_no_such_plugin.so)
imanav_expect(unknown_name 2 "neither a plugin library path nor a loaded plugin" conformance no_such_plugin)
imanav_expect(good_test_plugins 0 "PASS test_mixer deterministic.*[0-9]+ passed, 0 failed"
  conformance --quick ${TEST_PLUGIN_DIR}/libimanav_test_ticker.so ${TEST_PLUGIN_DIR}/libimanav_test_mixer.so
  ${TEST_PLUGIN_DIR}/libimanav_test_recorder.so)
imanav_expect(bad_range_filter 1 "FAIL test_bad_range_filter descriptor_valid .*outside its own range"
  conformance ${bad}/libimanav_test_bad_range_filter.so --quick)
imanav_expect(bad_unchecked_filter 1 "FAIL test_bad_unchecked_filter bad_inputs_rejected"
  conformance ${bad}/libimanav_test_bad_unchecked_filter.so --quick)
imanav_expect(bad_type_source 1 "FAIL test_bad_type_source ports_match_emissions .*a gnss on port .imu. declared imu"
  conformance ${bad}/libimanav_test_bad_type_source.so)
imanav_expect(bad_backwards_source 1 "FAIL test_bad_backwards_source timestamps_non_decreasing"
  conformance ${bad}/libimanav_test_bad_backwards_source.so)
imanav_expect(bad_revive_source 1 "FAIL test_bad_revive_source end_of_stream .*after reporting end of data"
  conformance ${bad}/libimanav_test_bad_revive_source.so)
imanav_expect(bad_early_node 1 "FAIL test_bad_early_node timestamps_non_decreasing .*before the input"
  conformance ${bad}/libimanav_test_bad_early_node.so)
imanav_expect(bad_finish_node 1 "FAIL test_bad_finish_node end_of_stream .*from finish"
  conformance ${bad}/libimanav_test_bad_finish_node.so)
imanav_expect(bad_nondeterministic_node 1 "FAIL test_bad_nondeterministic_node deterministic"
  conformance ${bad}/libimanav_test_bad_nondeterministic_node.so)
imanav_expect(bad_descriptor 1 "FAIL Test-Bad-Descriptor descriptor_valid .*not \\[a-z0-9_\\]"
  conformance ${bad}/libimanav_test_bad_descriptor.so)
