# imanav_library(NAME DIR [PUBLIC libs...] [PRIVATE libs...])
# One shared library imanav_NAME from src/DIR/*.cpp with the public headers
# of include/, exported as imanav::NAME. A library whose folder is still
# empty builds from one generated empty unit, so each area can grow
# independently.
function(imanav_library name dir)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  if(NOT sources)
    set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_${dir}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(imanav_${name} SHARED ${sources})
  add_library(imanav::${name} ALIAS imanav_${name})
  target_include_directories(imanav_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(imanav_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  set_target_properties(imanav_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS imanav_${name} EXPORT imanavTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# What every library shares: quantities with units, the one Gaussian
# generator, the configuration error with its source location, and the one
# strict YAML reader (a located tree, the scalar grammar, typed maps).
imanav_library(base base PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
# Navigation maths: plain C++ on Eigen, no runtime dependency, no file formats.
imanav_library(nav nav PUBLIC imanav_base Eigen3::Eigen)
# Estimators: plain C++ on Eigen, independent of the navigation code.
imanav_library(filters filters PUBLIC imanav_base Eigen3::Eigen)
# GCC 12 warns falsely (-Warray-bounds) in Eigen's AVX copy of a fixed
# 3-vector into a measurement vector of run-time size (at most 9) in
# SigmaPointFilter::updateSized<N, 3>: that 4-double packet path runs only
# for sizes >= 4, which GCC cannot see. A warning flag: the code is the same.
set_source_files_properties(src/filters/sigma_point_filter.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
# File formats (docs/data-formats.md): the dataset, CSV, KF-GINS and RTKLIB
# files, and the navigation models' YAML files (read by the base's YAML reader).
imanav_library(io io PUBLIC imanav_nav imanav_base Eigen3::Eigen PRIVATE yaml-cpp)
# Graph runtime: messages, parameters, plugins, YAML pipelines, executors.
# Quantities come from the base; the navigation maths is not needed.
imanav_library(core runtime
  PUBLIC imanav_base imanav_filters Eigen3::Eigen spdlog::spdlog
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(imanav_core PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE IMANAV_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
# Three-layer IMA-GPS fusion engine: plain C++ on the navigation maths and the estimators.
imanav_library(fusion fusion PUBLIC imanav_nav imanav_filters Eigen3::Eigen)
# Node SDK (docs/architecture.md): what node plugins share, in tree and out
# of tree: message conversions, parameter files, the array calibration rule,
# estimator parameters, decision reporting, epoch joining.
imanav_library(nodes nodes PUBLIC imanav_core imanav_fusion imanav_nav imanav_io)
# Plugin conformance kit (docs/conformance.md): checks any plugin library.
imanav_library(conformance conformance PUBLIC imanav_core imanav_filters PRIVATE imanav_nav imanav_fusion)
# Off-line IMU-array calibration (docs/calibration.md): plain C++ on the navigation maths.
imanav_library(calibration calibration PUBLIC imanav_nav Eigen3::Eigen PRIVATE imanav_io)

# DDS transport (docs/distributed.md): imanav messages over Cyclone DDS topics,
# middleware only. One IDL per message type in idl/, compiled by idlc at build
# time into C sources in the build tree; Cyclone DDS stays a private dependency.
find_package(CycloneDDS 0.10 REQUIRED)
find_program(IMANAV_IDLC idlc REQUIRED)
enable_language(C)
set(imanav_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(imanav_idl_out ${CMAKE_CURRENT_BINARY_DIR}/idl)
file(MAKE_DIRECTORY ${imanav_idl_out})
file(GLOB imanav_idl_files CONFIGURE_DEPENDS ${imanav_idl_dir}/*.idl)
set(imanav_idl_sources)
foreach(idl ${imanav_idl_files})
  get_filename_component(stem ${idl} NAME_WE)
  add_custom_command(
    OUTPUT ${imanav_idl_out}/${stem}.c ${imanav_idl_out}/${stem}.h
    COMMAND ${IMANAV_IDLC} -I ${imanav_idl_dir} -o ${imanav_idl_out} ${idl}
    DEPENDS ${imanav_idl_files}
    COMMENT "idlc ${stem}.idl"
    VERBATIM)
  list(APPEND imanav_idl_sources ${imanav_idl_out}/${stem}.c)
endforeach()
imanav_library(dds dds PUBLIC imanav_core PRIVATE CycloneDDS::ddsc)
target_sources(imanav_dds PRIVATE ${imanav_idl_sources})
target_include_directories(imanav_dds PRIVATE ${imanav_idl_out})
set_source_files_properties(${imanav_idl_sources} PROPERTIES COMPILE_OPTIONS -w)

# Split graphs over Cyclone DDS (docs/distributed.md): the runtime's
# Transport on imanav_dds streams.
imanav_library(deploy deploy PUBLIC imanav_core imanav_dds)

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
