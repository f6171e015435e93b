# Compile-only checks for firmware use: every public header on its own, in a translation unit
# built with exceptions and RTTI off and warnings as errors; plus a fixed-size planner that
# must link and run without the heap (see allocation_test in test/core).
file(GLOB _headers RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/scara_planner/*.hpp)
set(_tus)
foreach(h ${_headers})
  string(MAKE_C_IDENTIFIER ${h} _id)
  set(_tu ${CMAKE_CURRENT_BINARY_DIR}/standalone_${_id}.cpp)
  file(WRITE ${_tu}.in "#include \"${h}\"\n#include \"${h}\"  // include guard works\nint standalone_${_id}() { return 0; }\n")
  configure_file(${_tu}.in ${_tu} COPYONLY)
  list(APPEND _tus ${_tu})
endforeach()
add_library(scara_firmware_headers OBJECT ${_tus} firmware_planner.cpp)
target_link_libraries(scara_firmware_headers PRIVATE scara_planner::core)
target_compile_options(scara_firmware_headers PRIVATE -fno-exceptions -fno-rtti -Werror ${SCARA_PLANNER_WARNINGS})

# The core must not reach for ROS, Boost, iostreams or clocks.
add_test(NAME core_headers_are_pure
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/include/scara_planner
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pure_headers.cmake)

# ---------------------------------------------------------------------------------------------
# The example firmware (examples/firmware, doc/firmware.md), cross-built for both CPUs and run
# under QEMU, its plans compared with the host CLI's. These tests fail, never skip, when the
# Arm toolchain or QEMU is missing (scripts/install_deps.sh installs both).
set(_fw_src ${PROJECT_SOURCE_DIR}/examples/firmware)
set(_fw_scenarios reference_mr401 004_base_upper_arm 005_reach_sliver 007_elbow_flip 008_no_path_wall
                  009_no_path_ring 011_center_only 012_start_eq_goal 013_start_blocked)
set(_fw_files)
foreach(s ${_fw_scenarios})
  list(APPEND _fw_files ${SCARA_PLANNER_SCENARIO_DIR}/${s}.yaml)
endforeach()
find_program(SCARA_QEMU_ARM qemu-system-arm)
if(NOT SCARA_QEMU_ARM)
  set(SCARA_QEMU_ARM qemu-system-arm)  # the tests then fail with "not found"
endif()
find_program(SCARA_ARM_SIZE arm-none-eabi-size)
if(NOT SCARA_ARM_SIZE)
  set(SCARA_ARM_SIZE arm-none-eabi-size)
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
get_target_property(_fw_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _fw_eigen 0 _fw_eigen)

if(TARGET scara_planner_tools)
  # The host tool that writes examples/firmware/scenarios_data.hpp from the scenario files; the
  # checked-in copy must be what it writes today.
  add_executable(scara_firmware_data ${_fw_src}/scenario_to_cpp.cpp)
  target_link_libraries(scara_firmware_data PRIVATE scara_planner_tools)
  target_compile_options(scara_firmware_data PRIVATE ${SCARA_PLANNER_WARNINGS})
  add_test(NAME firmware_scenarios_data_current
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:scara_firmware_data>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenarios_data.hpp -DCHECKED_IN=${_fw_src}/scenarios_data.hpp
                   "-DFILES=${_fw_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scenarios_data.cmake)
endif()

# plan()'s painted stack depth on the reference case, bounded by the 4 KiB goal; doc/firmware.md
# gives the measured figures.
set(SCARA_FIRMWARE_MAX_STACK 4096)
foreach(cpu m7 m4f)
  if(cpu STREQUAL "m7")
    set(_machine mps2-an500)
  else()
    set(_machine mps2-an386)
  endif()
  set(_bin ${CMAKE_CURRENT_BINARY_DIR}/firmware-${cpu})
  add_test(NAME firmware_build_${cpu}
           COMMAND ${CMAKE_COMMAND} -DSRC=${_fw_src} -DBIN=${_bin}
                   -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/cmake/toolchains/cortex-${cpu}.cmake -DEIGEN=${_fw_eigen}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/build_firmware.cmake)
  set_tests_properties(firmware_build_${cpu} PROPERTIES FIXTURES_SETUP firmware_${cpu} TIMEOUT 1200
                       RESOURCE_LOCK firmware_build)
  if(TARGET scara_plan)
    add_test(NAME firmware_qemu_${cpu}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.py --qemu ${SCARA_QEMU_ARM}
                     --machine ${_machine} --kernel ${_bin}/scara_firmware.elf --cli $<TARGET_FILE:scara_plan>
                     --timeout 300 --max-stack ${SCARA_FIRMWARE_MAX_STACK} ${_fw_files})
    set_tests_properties(firmware_qemu_${cpu} PROPERTIES FIXTURES_REQUIRED firmware_${cpu} TIMEOUT 400)
  endif()
  add_test(NAME firmware_sizes_${cpu}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.py --size ${SCARA_ARM_SIZE}
                   --qemu ${SCARA_QEMU_ARM} --machine ${_machine} --dir ${_bin}
                   --max-text $<IF:$<STREQUAL:${cpu},m7>,49152,0> --max-ram 32768)
  set_tests_properties(firmware_sizes_${cpu} PROPERTIES FIXTURES_REQUIRED firmware_${cpu} TIMEOUT 120)
endforeach()
