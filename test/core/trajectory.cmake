# Trajectory-layer tests (issue 3: shortening, blending, time parameterisation, Cartesian
# goals, motion-time cost). Included from test/core/CMakeLists.txt; paths are relative to this
# file so that it can be included from anywhere.
scara_add_gtest(trajectory_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/trajectory_test.cpp)
if(TARGET scara_planner_tools)
  scara_add_gtest(shortcut_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/shortcut_test.cpp LIBS scara_planner_tools)
  scara_add_gtest(cartesian_goal_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cartesian_goal_test.cpp
                  LIBS scara_planner_tools)
endif()
# Stopping along the path (stopping.hpp).
scara_add_gtest(stopping_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/stopping_test.cpp)
