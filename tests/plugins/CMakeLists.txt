# Plugins used only by the runtime tests; they never land among the built-in
# plugins. Output: <build>/tests/plugins/ (and .../duplicate, .../broken).
set(TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins)
imanav_add_plugin(test_ticker SOURCES test_ticker.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} NO_INSTALL)
imanav_add_plugin(test_mixer SOURCES test_mixer.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} NO_INSTALL)
imanav_add_plugin(test_recorder SOURCES test_recorder.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} NO_INSTALL)
imanav_add_plugin(test_duplicate SOURCES test_duplicate.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/duplicate NO_INSTALL)
imanav_add_plugin(test_abi_mismatch SOURCES test_abi_mismatch.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/broken NO_INSTALL)
target_compile_definitions(test_abi_mismatch PRIVATE IMANAV_ABI_VERSION=999)
add_library(test_not_a_plugin MODULE test_not_a_plugin.cpp)
set_target_properties(test_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/broken)
set(IMANAV_TEST_PLUGINS test_ticker test_mixer test_recorder test_duplicate test_abi_mismatch test_not_a_plugin PARENT_SCOPE)

# Deliberately non-conforming plugins: the conformance kit must fail each.
file(GLOB IMANAV_BAD_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_*.cpp)
set(IMANAV_BAD_TEST_PLUGINS)
foreach(src ${IMANAV_BAD_PLUGIN_SOURCES})
  get_filename_component(bad ${src} NAME_WE)
  imanav_add_plugin(${bad} SOURCES ${src} OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/nonconforming NO_INSTALL)
  list(APPEND IMANAV_BAD_TEST_PLUGINS ${bad})
endforeach()
set(IMANAV_BAD_TEST_PLUGINS ${IMANAV_BAD_TEST_PLUGINS} PARENT_SCOPE)
