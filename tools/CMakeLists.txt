file(GLOB IMANAV_CLI_SOURCES CONFIGURE_DEPENDS imanav/*.cpp)
add_executable(imanav ${IMANAV_CLI_SOURCES})
target_link_libraries(imanav PRIVATE imanav::core imanav::io imanav::deploy imanav::conformance imanav::calibration CLI11::CLI11)
install(TARGETS imanav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
