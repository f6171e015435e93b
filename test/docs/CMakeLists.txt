# Documentation checks: links, repository paths and wording of every Markdown file.
find_program(SCARA_PLANNER_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SCARA_PLANNER_PYTHON3 python3)

add_test(NAME docs_check_self_test COMMAND ${SCARA_PLANNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --self-test)
add_test(NAME docs_check COMMAND ${SCARA_PLANNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_check_self_test docs_check PROPERTIES LABELS docs)
