# Example firmware for the QEMU MPS2 boards (doc/firmware.md). Configure with a toolchain file:
#   cmake -S examples/firmware -B build-m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake
#   cmake --build build-m7
#   qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
#     -kernel build-m7/scara_firmware.elf
# Targets: scara_firmware.elf (the reference case and the scenarios of scenarios_data.hpp,
# -O2), scara_plan_minimal.elf (configure + setObstacles + plan of the reference case, -Os, no
# output: the planning code's flash size) and scara_trajectory_minimal.elf (the same plus the
# trajectory layer).
cmake_minimum_required(VERSION 3.16)
project(scara_firmware C CXX)

if(NOT CMAKE_CROSSCOMPILING OR NOT DEFINED SCARA_ARM_CPU_FLAGS)
  message(FATAL_ERROR "configure with -DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/toolchains/cortex-m7.cmake (or cortex-m4f.cmake)")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(SCARA_PLANNER_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen's headers (header-only: the host's copy serves)")
if(NOT EXISTS ${EIGEN3_INCLUDE_DIR}/Eigen/Core)
  message(FATAL_ERROR "Eigen not found in EIGEN3_INCLUDE_DIR=${EIGEN3_INCLUDE_DIR}")
endif()
string(REGEX MATCH "cortex-m[0-9]+" _cpu "${SCARA_ARM_CPU_FLAGS}")
if(_cpu STREQUAL "cortex-m4")
  set(_cpu "cortex-m4f")
endif()
set(SCARA_FIRMWARE_CPU ${_cpu} CACHE STRING "Printed by the firmware")

# scara_firmware_image(<name> OPT <flag> SOURCES ...): one bare-metal image with a map file.
function(scara_firmware_image name)
  cmake_parse_arguments(ARG "" "OPT" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} startup.cpp)
  target_include_directories(${name} PRIVATE ${SCARA_PLANNER_ROOT}/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
  target_compile_definitions(${name} PRIVATE NDEBUG SCARA_FIRMWARE_CPU="${SCARA_FIRMWARE_CPU}")
  target_compile_options(${name} PRIVATE ${ARG_OPT} -fstack-usage -Wall -Wextra -Werror -Wno-psabi)
  target_link_options(${name} PRIVATE ${ARG_OPT} -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -nostartfiles
                      --specs=nano.specs --specs=nosys.specs -Wl,-Map=$<TARGET_FILE:${name}>.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
  add_custom_command(TARGET ${name} POST_BUILD COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>)
endfunction()

scara_firmware_image(scara_firmware.elf OPT -O2 SOURCES main.cpp)
scara_firmware_image(scara_plan_minimal.elf OPT -Os SOURCES minimal_plan.cpp)
scara_firmware_image(scara_trajectory_minimal.elf OPT -Os SOURCES minimal_trajectory.cpp)
