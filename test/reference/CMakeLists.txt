# Self-tests of the independent reference (test oracle) used by the core and property tests.
scara_add_gtest(reference_test SOURCES reference_test.cpp)
scara_add_gtest(reference_polygon_test SOURCES reference_polygon_test.cpp)
# Issue 17: the workcell scenarios (test/scenarios/workcell) read with yaml-cpp here, checked
# against the reference.
find_package(yaml-cpp QUIET)
if(yaml-cpp_FOUND)
  scara_add_gtest(workcell_scenarios_test SOURCES workcell_scenarios_test.cpp LIBS yaml-cpp)
else()
  message(WARNING "yaml-cpp not found: workcell_scenarios_test is not built")
endif()

# The jerk-limited building blocks against ruckig (PyPI), an independent time-optimal
# trajectory generator, run from the virtual environment scripts/install_deps.sh makes (ruckig is
# a reference of the tests only, never a dependency of the core).
set(SCARA_REFERENCE_PYTHON "/opt/scara_planner/venv/bin/python3" CACHE FILEPATH
    "Python with ruckig for the reference tests (made by scripts/install_deps.sh)")
add_executable(jerk_probe jerk_probe.cpp)
target_link_libraries(jerk_probe PRIVATE scara_planner::core)
target_compile_options(jerk_probe PRIVATE ${SCARA_PLANNER_WARNINGS})
add_test(NAME ruckig_reference
         COMMAND ${SCARA_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ruckig_reference_test.py $<TARGET_FILE:jerk_probe>)
set_tests_properties(ruckig_reference PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed")
