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
