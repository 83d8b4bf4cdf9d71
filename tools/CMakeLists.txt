file(GLOB IMANAV_CLI_SOURCES CONFIGURE_DEPENDS imanav/*.cpp)
add_executable(imanav ${IMANAV_CLI_SOURCES})
target_link_libraries(imanav PRIVATE imanav::core imanav::io imanav::deploy imanav::conformance imanav::calibration
                                     CLI11::CLI11 Boost::headers)
# `imanav plot` runs plot_run.py: installed into share/imanav/tools, found in
# this source tree when imanav runs from the build tree.
target_compile_definitions(imanav PRIVATE IMANAV_SOURCE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS imanav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot_run.py DESTINATION ${CMAKE_INSTALL_DATADIR}/imanav/tools)
