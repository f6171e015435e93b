<launch>
  <!-- The scara_planner node with the reference arm's parameters, robot_state_publisher for
       the URDF and, with rviz:=true, RViz with the shipped configuration. -->
  <arg name="config" default="$(find scara_planner)/config/mr_401_600.yaml" doc="node parameters"/>
  <arg name="urdf" default="$(find scara_planner)/urdf/mr_401_600.urdf" doc="robot model (plain URDF)"/>
  <arg name="execute" default="false" doc="simulate execution: publish joint_states along each trajectory"/>
  <arg name="execution" default="" doc="move_to back end: simulated | controller | none; empty = from execute"/>
  <arg name="command" default="command" doc="controller back end: the joint_trajectory_controller's command topic"/>
  <arg name="initial_configuration_deg" default="[0.0, 0.0]" doc="simulated start configuration, deg"/>
  <arg name="third_axis" default="false" doc="plan the Z axis too (config/mr_401_600_third_axis.yaml); needs execute false"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find scara_planner)/rviz/scara_planner.rviz"/>
  <arg name="output" default="screen"/>

  <param name="robot_description" textfile="$(arg urdf)"/>

  <node pkg="scara_planner" type="planner_node" name="scara_planner" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(arg third_axis)" command="load" file="$(find scara_planner)/config/mr_401_600_third_axis.yaml"/>
    <param name="execute" value="$(arg execute)"/>
    <param name="execution" type="str" value="$(arg execution)"/>
    <remap from="command" to="$(arg command)"/>
    <rosparam param="initial_configuration_deg" subst_value="true">$(arg initial_configuration_deg)</rosparam>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
