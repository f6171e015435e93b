# Unit tests of the core, against independent references in test/reference.
scara_add_gtest(core_test
  SOURCES grid_test.cpp kinematics_test.cpp cspace_test.cpp planner_test.cpp obstacle_map_test.cpp
          jump_point_test.cpp trig_test.cpp shape_test.cpp fixed_workspace_test.cpp memory_budget_test.cpp
  LIBS scara_planner_tools)
# Its own binary: it replaces the global operator new to count allocations.
scara_add_gtest(allocation_test SOURCES allocation_test.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/trajectory.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/trajectory.cmake)
endif()
# The third axis and jerk-limited timing (jerk.hpp, third_axis.hpp).
scara_add_gtest(third_axis_test SOURCES third_axis_test.cpp)
