# Every folder here is one plugin with its own CMakeLists.txt.
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# One target that builds every built-in plugin (tests depend on it).
get_property(builtin GLOBAL PROPERTY IMANAV_BUILTIN_PLUGINS)
add_custom_target(imanav_builtin_plugins DEPENDS ${builtin})
