# Documentation checks: links, repository paths and wording of every Markdown file, and the
# API reference generated from the headers without a warning.
find_program(SCARA_PLANNER_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SCARA_PLANNER_PYTHON3 python3)
find_program(SCARA_PLANNER_DOXYGEN doxygen)

add_test(NAME docs_check_self_test COMMAND ${SCARA_PLANNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --self-test)
add_test(NAME docs_check COMMAND ${SCARA_PLANNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME doxygen_reference
         COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${SCARA_PLANNER_DOXYGEN} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reference -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
set_tests_properties(docs_check_self_test docs_check doxygen_reference PROPERTIES LABELS docs)
