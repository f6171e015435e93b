<launch>
  <!-- A pick-and-place cell, animated: the boxes of bench/bench_workcell.cpp (a conveyor, a part
       feeder, two trays, a column and a camera post, each a 4-vertex polygon) inside a keep-in
       fence, and a plan from above tray 1 (-120, -30) deg to the feeder's pick point (20, 40) deg
       that goes around them, executed in simulation and shown in RViz. With loop:=true the arm
       goes back and forth. The links are capsules of radii 0.02 and 0.015 m, as in the benchmark. -->
  <arg name="rviz" default="true"/>
  <arg name="loop" default="true"/>
  <arg name="rviz_config" default="$(find scara_planner)/rviz/scara_planner.rviz"/>

  <include file="$(find scara_planner)/launch/planner.launch">
    <arg name="execute" value="true"/>
    <arg name="initial_configuration_deg" value="[-120.0, -30.0]"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
  </include>
  <!-- Overrides the config's link_radii (a later definition of a parameter wins). -->
  <rosparam param="scara_planner/link_radii">[0.02, 0.015]</rosparam>

  <node pkg="scara_planner" type="demo_client" name="workcell_demo" output="screen">
    <!-- The boxes' corners, m, base frame: bench_workcell's kBoxes (centre, size, yaw) turned
         into vertices (Shape::makeBox) and rounded to 0.1 mm. -->
    <rosparam>
      polygons:
        - [-0.45, 0.47, 0.45, 0.47, 0.45, 0.59, -0.45, 0.59]                         # conveyor: (0.0, 0.53), 0.9 x 0.12, 0 deg
        - [0.41, -0.09, 0.51, -0.09, 0.51, 0.13, 0.41, 0.13]                         # part feeder: (0.46, 0.02), 0.1 x 0.22, 0 deg
        - [-0.4147, -0.3837, -0.2643, -0.329, -0.3053, -0.2163, -0.4557, -0.271]     # tray 1: (-0.36, -0.3), 0.16 x 0.12, 20 deg
        - [0.1024, -0.4871, 0.2403, -0.5114, 0.2576, -0.4129, 0.1197, -0.3886]       # tray 2: (0.18, -0.45), 0.14 x 0.1, -10 deg
        - [-0.45, 0.1705, -0.4005, 0.22, -0.45, 0.2695, -0.4995, 0.22]               # column: (-0.45, 0.22), 0.07 x 0.07, 45 deg
        - [0.305, 0.335, 0.355, 0.335, 0.355, 0.385, 0.305, 0.385]                   # camera post: (0.33, 0.36), 0.05 x 0.05, 0 deg
      keep_in: [-0.56, -0.58, 0.58, -0.58, 0.58, 0.62, -0.56, 0.62]                  # the fence, m
      start_deg: [-120.0, -30.0]                                                     # above tray 1
      goal_deg: [20.0, 40.0]                                                         # above the feeder's pick point
      pause: 1.0                                                                     # s, at each end when looping
    </rosparam>
    <param name="loop" value="$(arg loop)"/>
  </node>
</launch>
