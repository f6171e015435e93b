# Randomised property tests against the independent reference, and named numerical
# edge cases and input limits. See doc/reliability.md for the batches and how to replay a seed.
set(_scara_property_libs)
if(TARGET scara_planner_tools)
  set(_scara_property_libs scara_planner_tools)
endif()
# Own main(): takes --seed/--cases/--first (or SCARA_PROPERTY_*), prints the seed.
scara_add_gtest(property_test SOURCES property_test.cpp)
scara_add_gtest(edge_cases_test SOURCES edge_cases_test.cpp LIBS ${_scara_property_libs})
if(NOT TARGET scara_planner_tools)
  target_compile_definitions(edge_cases_test PRIVATE SCARA_EDGE_NO_TOOLS=1)
endif()
# Issue 17: polygons, boxes and the keep-in fence against the reference. Own main(): takes
# --seed/--cases/--first (or SCARA_POLYGON_*), prints the seed.
scara_add_gtest(polygon_property_test SOURCES polygon_property_test.cpp)
scara_add_gtest(shape_input_test SOURCES shape_input_test.cpp)
