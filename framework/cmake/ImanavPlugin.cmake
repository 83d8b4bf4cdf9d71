# imanav_add_plugin(NAME SOURCES... [LIBS ...])
# Builds a runtime-loaded plugin library into lib/imanav/plugins/ of the build
# tree (and installs it to the same relative place), so `imanav` finds it
# next to itself.
function(imanav_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE imanav::core ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES
    PREFIX "libimanav_"
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${IMANAV_PLUGIN_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${IMANAV_PLUGIN_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY IMANAV_BUILTIN_PLUGINS ${name})
endfunction()
