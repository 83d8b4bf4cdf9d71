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

# imanav_idlc(OUT_VAR IDL_ROOT OUT_ROOT FILES...): runs idlc on each IDL file
# (below IDL_ROOT, includes resolved from IDL_ROOT) into the same relative
# folder below OUT_ROOT; OUT_VAR gets the generated C sources. Every file
# depends on all of FILES (they include each other). The generated code is
# compiled without warnings: it is idlc's, not ours.
function(imanav_idlc out_var idl_root out_root)
  set(sources)
  foreach(idl ${ARGN})
    file(RELATIVE_PATH rel ${idl_root} ${idl})
    get_filename_component(rel_dir ${rel} DIRECTORY)
    get_filename_component(stem ${idl} NAME_WE)
    set(out_dir ${out_root}/${rel_dir})
    file(MAKE_DIRECTORY ${out_dir})
    add_custom_command(
      OUTPUT ${out_dir}/${stem}.c ${out_dir}/${stem}.h
      COMMAND ${IMANAV_IDLC} -x final -I ${idl_root} -o ${out_dir} ${idl}
      DEPENDS ${ARGN}
      COMMENT "idlc ${rel}"
      VERBATIM)
    list(APPEND sources ${out_dir}/${stem}.c)
  endforeach()
  set_source_files_properties(${sources} PROPERTIES COMPILE_OPTIONS -w)
  set(${out_var} ${sources} PARENT_SCOPE)
endfunction()

set(imanav_idl_out ${CMAKE_CURRENT_BINARY_DIR}/idl)
file(GLOB imanav_idl_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/*.idl)
imanav_idlc(imanav_idl_sources ${CMAKE_CURRENT_SOURCE_DIR}/idl ${imanav_idl_out} ${imanav_idl_files})
imanav_library(dds dds PUBLIC imanav_core PRIVATE CycloneDDS::ddsc)
target_sources(imanav_dds PRIVATE ${imanav_idl_sources})
target_include_directories(imanav_dds PRIVATE ${imanav_idl_out})

# ROS 2 message types (docs/ros2.md): idl/ros2/<package>/msg/<Type>_.idl laid
# out as ROS 2's rosidl_generator_dds_idl writes them (DDS type names
# <package>::msg::dds_::<Type>_), compiled like the types above. Their C
# structs are the API (a ROS 2 node on Cyclone DDS writes them directly), so
# Cyclone DDS and the generated headers are public here.
set(imanav_ros2_idl_root ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2)
set(imanav_ros2_idl_out ${CMAKE_CURRENT_BINARY_DIR}/idl_ros2)
file(GLOB_RECURSE imanav_ros2_idl_files CONFIGURE_DEPENDS ${imanav_ros2_idl_root}/*.idl)
imanav_idlc(imanav_ros2_idl_sources ${imanav_ros2_idl_root} ${imanav_ros2_idl_out} ${imanav_ros2_idl_files})
imanav_library(ros2 ros2 PUBLIC imanav_core imanav_dds imanav_nav CycloneDDS::ddsc)
target_sources(imanav_ros2 PRIVATE ${imanav_ros2_idl_sources})
target_include_directories(imanav_ros2 PUBLIC
  $<BUILD_INTERFACE:${imanav_ros2_idl_out}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/imanav/ros2_idl>)
install(DIRECTORY ${imanav_ros2_idl_out}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/imanav/ros2_idl
        FILES_MATCHING PATTERN "*.h")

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
