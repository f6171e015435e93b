<?xml version="1.0"?>
<package format="3">
  <name>scara_planner</name>
  <version>0.1.0</version>
  <description>
    Collision-free motion planning for two-link SCARA arms in the horizontal plane: circular
    obstacles mapped in closed form to a joint-space grid, A* search, shortening and time
    parameterisation. Header-only C++17 core (Eigen only) plus a thin ROS 1 node.
  </description>
  <maintainer email="dev@scara-planner.local">scara_planner developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- The core needs only Eigen. -->
  <depend>eigen</depend>
  <!-- The command-line program reads scenario files and writes JSON. -->
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>yaml-cpp</exec_depend>
  <build_depend>nlohmann-json-dev</build_depend>

  <!-- The ROS 1 node (src/ros/): messages, the plan service, markers, simulated execution. -->
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <!-- The move_to action (action/MoveTo.action) and its server. -->
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <!-- planner.launch: robot model for RViz, optional RViz itself. -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
