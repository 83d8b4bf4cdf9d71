# Navigation maths: plain C++ on Eigen, no runtime dependency.
# A library whose folder is still empty builds from one generated empty unit,
# so each area can grow independently.
function(imanav_sources var dir)
  file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  if(NOT found)
    set(found ${CMAKE_CURRENT_BINARY_DIR}/empty_${dir}.cpp)
    file(WRITE ${found} "")
  endif()
  set(${var} ${found} PARENT_SCOPE)
endfunction()

imanav_sources(IMANAV_NAV_SOURCES nav)
add_library(imanav_nav SHARED ${IMANAV_NAV_SOURCES})
add_library(imanav::nav ALIAS imanav_nav)
target_include_directories(imanav_nav PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imanav_nav PUBLIC Eigen3::Eigen yaml-cpp)
set_target_properties(imanav_nav PROPERTIES EXPORT_NAME nav)

# Estimators: plain C++ on Eigen, independent of the navigation code.
imanav_sources(IMANAV_FILTER_SOURCES filters)
add_library(imanav_filters SHARED ${IMANAV_FILTER_SOURCES})
add_library(imanav::filters ALIAS imanav_filters)
target_include_directories(imanav_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imanav_filters PUBLIC Eigen3::Eigen)
set_target_properties(imanav_filters PROPERTIES EXPORT_NAME filters)

# Graph runtime: messages, parameters, plugins, YAML pipelines, executors.
imanav_sources(IMANAV_RUNTIME_SOURCES runtime)
add_library(imanav_core SHARED ${IMANAV_RUNTIME_SOURCES})
add_library(imanav::core ALIAS imanav_core)
target_include_directories(imanav_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imanav_core
  PUBLIC imanav_nav imanav_filters Eigen3::Eigen spdlog::spdlog
  PRIVATE yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(imanav_core PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE IMANAV_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
set_target_properties(imanav_core PROPERTIES EXPORT_NAME core)

install(TARGETS imanav_nav imanav_filters imanav_core EXPORT imanavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/imanav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imanav/configs)
install(FILES cmake/ImanavPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imanav)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/imanavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/imanavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imanav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/imanavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/imanavConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/imanavConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imanav)
install(EXPORT imanavTargets NAMESPACE imanav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imanav)

# Three-layer IMA-GPS fusion engine: plain C++ on the navigation maths and the estimators.
imanav_sources(IMANAV_FUSION_SOURCES fusion)
add_library(imanav_fusion SHARED ${IMANAV_FUSION_SOURCES})
add_library(imanav::fusion ALIAS imanav_fusion)
target_include_directories(imanav_fusion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imanav_fusion PUBLIC imanav_nav imanav_filters Eigen3::Eigen)
set_target_properties(imanav_fusion PROPERTIES EXPORT_NAME fusion)
install(TARGETS imanav_fusion EXPORT imanavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Plugin conformance kit (docs/conformance.md): checks any plugin library.
imanav_sources(IMANAV_CONFORMANCE_SOURCES conformance)
add_library(imanav_conformance SHARED ${IMANAV_CONFORMANCE_SOURCES})
add_library(imanav::conformance ALIAS imanav_conformance)
target_link_libraries(imanav_conformance PUBLIC imanav_core imanav_filters)
set_target_properties(imanav_conformance PROPERTIES EXPORT_NAME conformance)
install(TARGETS imanav_conformance EXPORT imanavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Off-line IMU-array calibration (docs/calibration.md): plain C++ on the navigation maths.
imanav_sources(IMANAV_CALIBRATION_SOURCES calibration)
add_library(imanav_calibration SHARED ${IMANAV_CALIBRATION_SOURCES})
add_library(imanav::calibration ALIAS imanav_calibration)
target_include_directories(imanav_calibration PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imanav_calibration PUBLIC imanav_nav Eigen3::Eigen)
set_target_properties(imanav_calibration PROPERTIES EXPORT_NAME calibration)
install(TARGETS imanav_calibration EXPORT imanavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
