cmake_minimum_required(VERSION 3.16)
project(scara_planner VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller chose otherwise: the planner's figures are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(SCARA_PLANNER_BUILD_ROS AUTO CACHE STRING "Build the ROS 1 node: ON, OFF or AUTO (when catkin is found)")
set(_scara_ros OFF)
if(SCARA_PLANNER_BUILD_ROS STREQUAL "AUTO")
  find_package(catkin QUIET)
  if(catkin_FOUND)
    set(_scara_ros ON)
  endif()
elseif(SCARA_PLANNER_BUILD_ROS)
  set(_scara_ros ON)
endif()
option(SCARA_PLANNER_BUILD_TOOLS "Build the scara_plan command-line program" ON)
# In a ROS workspace (catkin_make, colcon build) the package's tests are the ROS ones (built by
# the `tests` target, run by `catkin_make run_tests` / `colcon test`, switched by
# CATKIN_ENABLE_TESTING); the core's and the CLI's suites are only built there when asked for
# with -DSCARA_PLANNER_BUILD_TESTS=ON. scripts/run_tests.sh runs them in a plain CMake build.
if(_scara_ros)
  option(SCARA_PLANNER_BUILD_TESTS "Build the core's and the CLI's test suites" OFF)
else()
  option(SCARA_PLANNER_BUILD_TESTS "Build the core's and the CLI's test suites" ON)
endif()
option(SCARA_PLANNER_BUILD_BENCH "Build the benchmark (needs Boost.Graph and OMPL)" OFF)
option(SCARA_PLANNER_SANITIZE "Build tests and tools with AddressSanitizer + UBSan" OFF)
option(SCARA_PLANNER_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------------------------
# The core: header-only, C++17 + Eigen.
add_library(scara_planner_core INTERFACE)
add_library(scara_planner::core ALIAS scara_planner_core)
set_target_properties(scara_planner_core PROPERTIES EXPORT_NAME core)
target_include_directories(scara_planner_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(scara_planner_core INTERFACE Eigen3::Eigen)
target_compile_features(scara_planner_core INTERFACE cxx_std_17)

set(SCARA_PLANNER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(SCARA_PLANNER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------------
# ROS 1 (catkin) part: messages, node, rostests. Must come before targets that catkin wraps.
if(_scara_ros AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ros.cmake)
  include(cmake/ros.cmake)
endif()

# ---------------------------------------------------------------------------------------------
# Programs: the scenario reader (yaml-cpp) and the CLI.
if(SCARA_PLANNER_BUILD_TOOLS)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(scara_planner_tools STATIC
    src/scenario.cpp
    src/plan_report.cpp
    src/scenario_runner.cpp
    src/plot/svg_writer.cpp src/plot/figure_common.cpp src/plot/plot_data.cpp src/plot/cspace_plot.cpp
    src/plot/workspace_plot.cpp src/plot/motion_plot.cpp src/plot/side_plot.cpp src/plot/html_index.cpp
    src/plot/write_plots.cpp)
  target_include_directories(scara_planner_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(scara_planner_tools PUBLIC scara_planner::core yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_options(scara_planner_tools PRIVATE ${SCARA_PLANNER_WARNINGS})
  set_target_properties(scara_planner_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)

  add_executable(scara_plan src/scara_plan_main.cpp)
  target_link_libraries(scara_plan PRIVATE scara_planner_tools)
  target_compile_options(scara_plan PRIVATE ${SCARA_PLANNER_WARNINGS})
  if(_scara_ros)
    install(TARGETS scara_plan RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
    install(TARGETS scara_plan RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
  else()
    install(TARGETS scara_plan RUNTIME DESTINATION bin)
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Install and export the core for plain-CMake consumers (find_package(scara_planner)). Under
# catkin, catkin_package() writes the package config instead.
include(GNUInstallDirs)
install(DIRECTORY include/scara_planner DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(NOT _scara_ros)
  include(CMakePackageConfigHelpers)
  install(TARGETS scara_planner_core EXPORT scara_plannerTargets)
  install(EXPORT scara_plannerTargets NAMESPACE scara_planner::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scara_planner)
  configure_package_config_file(cmake/scara_plannerConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/scara_plannerConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scara_planner)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/scara_plannerConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scara_plannerConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/scara_plannerConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scara_planner)
endif()

# ---------------------------------------------------------------------------------------------
if(SCARA_PLANNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SCARA_PLANNER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SCARA_PLANNER_FUZZ)
  add_subdirectory(test/fuzz)
endif()
