# ROS 1 (catkin) part of scara_planner: messages, the planner node, its launch/config files and
# the rostests. Included from the top-level CMakeLists.txt before any other target is defined,
# because catkin_package() sets the output directories of everything defined after it.

find_package(catkin REQUIRED COMPONENTS
  roscpp message_generation std_msgs geometry_msgs sensor_msgs trajectory_msgs visualization_msgs
  nav_msgs tf2 tf2_ros actionlib actionlib_msgs)

add_message_files(DIRECTORY msg FILES Circle.msg CircleObstacles.msg PolygonObstacle.msg Workcell.msg)
add_service_files(DIRECTORY srv FILES Plan.srv)
add_action_files(DIRECTORY action FILES MoveTo.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs trajectory_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs sensor_msgs trajectory_msgs
                 visualization_msgs nav_msgs tf2 tf2_ros actionlib actionlib_msgs
  DEPENDS EIGEN3)

# The ROS layer: converters, markers and the node class. The trajectories are the core's
# (trajectory.hpp, third_axis.hpp), run through the pipeline shared with scara_plan
# (smoothPath / chooseCartesianGoals in include/scara_planner/pipeline.hpp).
add_library(scara_planner_ros STATIC
  src/ros/conversions.cpp
  src/ros/markers.cpp
  src/ros/plan_reply.cpp
  src/ros/planner_ros.cpp
  src/ros/execution.cpp
  src/ros/move_to_server.cpp)
target_include_directories(scara_planner_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/ros)
target_include_directories(scara_planner_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(scara_planner_ros PUBLIC scara_planner::core ${catkin_LIBRARIES})
target_compile_options(scara_planner_ros PRIVATE ${SCARA_PLANNER_WARNINGS})
add_dependencies(scara_planner_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(scara_planner_node src/ros/planner_node.cpp)
set_target_properties(scara_planner_node PROPERTIES OUTPUT_NAME planner_node)
target_link_libraries(scara_planner_node PRIVATE scara_planner_ros)
target_compile_options(scara_planner_node PRIVATE ${SCARA_PLANNER_WARNINGS})

# Reference-case demo client (demo.launch) and the service round-trip benchmark.
add_executable(scara_planner_demo_client src/ros/demo_client.cpp)
set_target_properties(scara_planner_demo_client PROPERTIES OUTPUT_NAME demo_client)
target_include_directories(scara_planner_demo_client SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(scara_planner_demo_client PRIVATE ${catkin_LIBRARIES})
add_dependencies(scara_planner_demo_client ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS scara_planner_node scara_planner_demo_client
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config urdf rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/move_to.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  # Tier 1: plain gtest of the converters, the markers and the node's use of the core pipeline (no master).
  catkin_add_gtest(scara_planner_ros_conversions_test test/ros/conversions_test.cpp)
  if(TARGET scara_planner_ros_conversions_test)
    target_link_libraries(scara_planner_ros_conversions_test scara_planner_ros GTest::gtest_main)
    target_include_directories(scara_planner_ros_conversions_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test/ros)
  endif()

  # Tier 2: rostest, a real master and the real node, C++ gtest clients.
  # The move_to action: simulated arm, and the controller back end against a fake controller.
  add_executable(scara_planner_fake_controller test/ros/fake_controller.cpp)
  set_target_properties(scara_planner_fake_controller PROPERTIES OUTPUT_NAME fake_controller)
  target_include_directories(scara_planner_fake_controller SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(scara_planner_fake_controller PRIVATE ${catkin_LIBRARIES})

  foreach(t planner_node replan flood fallbacks many_obstacles move_to move_to_controller third_axis)
    add_rostest_gtest(scara_planner_ros_${t}_test test/ros/${t}.test test/ros/${t}_test.cpp)
    if(TARGET scara_planner_ros_${t}_test)
      target_link_libraries(scara_planner_ros_${t}_test ${catkin_LIBRARIES})
      target_include_directories(scara_planner_ros_${t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test/ros
                                                                     ${CMAKE_CURRENT_SOURCE_DIR}/bench
                                                                     ${catkin_INCLUDE_DIRS})
      add_dependencies(scara_planner_ros_${t}_test ${PROJECT_NAME}_generate_messages_cpp scara_planner_node
                       scara_planner_fake_controller)
    endif()
  endforeach()
  # The third-axis test checks the tool with the core's toolMargin.
  if(TARGET scara_planner_ros_third_axis_test)
    target_link_libraries(scara_planner_ros_third_axis_test scara_planner::core)
  endif()

  # The plan service round trip from a C++ client: prints median/min/max, asserts only that
  # every call succeeds (a benchmark, not a timed test). Also runnable by itself:
  #   rostest scara_planner plan_service_bench.test
  add_rostest_gtest(scara_planner_plan_service_bench test/ros/plan_service_bench.test src/ros/plan_service_bench.cpp)
  if(TARGET scara_planner_plan_service_bench)
    target_link_libraries(scara_planner_plan_service_bench ${catkin_LIBRARIES})
    target_include_directories(scara_planner_plan_service_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench ${catkin_INCLUDE_DIRS})
    add_dependencies(scara_planner_plan_service_bench ${PROJECT_NAME}_generate_messages_cpp scara_planner_node)
  endif()
  # The move_to action's round trip (goal -> first feedback, planning phase); same kind of benchmark:
  #   rostest scara_planner move_to_bench.test
  add_rostest_gtest(scara_planner_move_to_bench test/ros/move_to_bench.test src/ros/move_to_bench.cpp)
  if(TARGET scara_planner_move_to_bench)
    target_link_libraries(scara_planner_move_to_bench ${catkin_LIBRARIES})
    target_include_directories(scara_planner_move_to_bench PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(scara_planner_move_to_bench ${PROJECT_NAME}_generate_messages_cpp scara_planner_node)
  endif()
endif()
