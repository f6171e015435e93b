# cmake -DSRC=<examples/firmware> -DBIN=<dir> -DTOOLCHAIN=<file> -DEIGEN=<dir> -P build_firmware.cmake
# Configures and builds the example firmware with a toolchain file; fails when either step does
# (a missing Arm toolchain is an error, not a skip).
foreach(v SRC BIN TOOLCHAIN EIGEN)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "build_firmware.cmake needs -D${v}=...")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC} -B ${BIN} -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
                        -DEIGEN3_INCLUDE_DIR=${EIGEN} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the firmware failed (${rc}); is gcc-arm-none-eabi installed?")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BIN} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the firmware failed (${rc})")
endif()
