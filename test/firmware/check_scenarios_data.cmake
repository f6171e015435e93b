# cmake -DTOOL=<scara_firmware_data> -DOUT=<file> -DCHECKED_IN=<file> -DFILES=<a;b;...> -P ...
# Writes the firmware's scenario data from the scenario files and fails when it differs from
# the checked-in examples/firmware/scenarios_data.hpp.
execute_process(COMMAND ${TOOL} ${OUT} ${FILES} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scenario_to_cpp failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${CHECKED_IN} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${CHECKED_IN} is out of date: copy ${OUT} over it")
endif()
message(STATUS "scenarios_data.hpp matches the scenario files")
