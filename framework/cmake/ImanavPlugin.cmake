# imanav_add_plugin(NAME SOURCES ... [LIBS ...] [OUTPUT_DIRECTORY DIR] [NO_INSTALL])
# Builds a runtime-loaded plugin library. By default it lands in
# lib/imanav/plugins/ of the build tree and installs to the same relative
# place, so `imanav` finds it next to itself.
function(imanav_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${IMANAV_PLUGIN_OUTPUT_DIR})
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE imanav::core ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES
    PREFIX "libimanav_"
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    INSTALL_RPATH "$ORIGIN/../..")
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${IMANAV_PLUGIN_INSTALL_DIR})
    set_property(GLOBAL APPEND PROPERTY IMANAV_BUILTIN_PLUGINS ${name})
  endif()
endfunction()
