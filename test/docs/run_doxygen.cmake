# Builds the API reference into the build tree with the repository's Doxyfile and fails on
# any warning (the Doxyfile sets WARN_AS_ERROR = FAIL_ON_WARNINGS).
#   cmake -DDOXYGEN=<doxygen> -DSOURCE_DIR=<repo> -DOUT=<dir> -P run_doxygen.cmake
if(NOT DOXYGEN)
  message(FATAL_ERROR "doxygen not found: install it (scripts/install_deps.sh installs Debian's doxygen)")
endif()
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/Doxyfile.test "@INCLUDE = ${SOURCE_DIR}/Doxyfile\nOUTPUT_DIRECTORY = ${OUT}\nWARN_LOGFILE = ${OUT}/warnings.log\n")
execute_process(COMMAND ${DOXYGEN} ${OUT}/Doxyfile.test WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
if(EXISTS ${OUT}/warnings.log)
  file(READ ${OUT}/warnings.log warnings)
endif()
if(NOT rc EQUAL 0 OR NOT "${warnings}" STREQUAL "")
  message("${warnings}")
  message(FATAL_ERROR "doxygen: the API reference has warnings (exit ${rc}); every public type and function needs a doc comment")
endif()
message(STATUS "API reference: ${OUT}/html/index.html, no warnings")
