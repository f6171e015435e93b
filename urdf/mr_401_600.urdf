<?xml version="1.0"?>
<!-- SCARA MR-401-600, the reference arm: column (base_link), upper arm L1 = 0.35 m, forearm
     L2 = 0.25 m, both revolute about Z and limited to +-120 deg, and at the forearm's end the
     vertical axis (quill_joint, prismatic: the planner's Z joint with z_stroke) with the tool.
     Keep link lengths, limits, arm_bottom_z, z_stroke and tool_radius equal to config/mr_401_600*.yaml. Plain URDF (no xacro in Debian). -->
<robot name="mr_401_600">
  <material name="column"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="arm"><color rgba="0.95 0.6 0.1 1"/></material>
  <material name="forearm"><color rgba="0.95 0.75 0.2 1"/></material>
  <material name="steel"><color rgba="0.75 0.75 0.8 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.135"/>
      <geometry><cylinder radius="0.06" length="0.27"/></geometry>
      <material name="column"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.135"/>
      <geometry><cylinder radius="0.06" length="0.27"/></geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1.5707963267948966"/>
  </joint>

  <link name="upper_arm">
    <visual>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.06 0.05"/></geometry>
      <material name="arm"/>
    </visual>
    <visual>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
      <material name="arm"/>
    </visual>
    <collision>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.06 0.05"/></geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.35 0 -0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="50" velocity="2.0943951023931953"/>
  </joint>

  <link name="forearm">
    <visual>
      <origin xyz="0.125 0 0"/>
      <geometry><box size="0.25 0.05 0.04"/></geometry>
      <material name="forearm"/>
    </visual>
    <visual>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="forearm"/>
    </visual>
    <collision>
      <origin xyz="0.125 0 0"/>
      <geometry><box size="0.25 0.05 0.04"/></geometry>
    </collision>
  </link>

  <!-- The vertical axis (joint 3 of the real arm): a prismatic quill at the forearm's end. Its
       position is the height of the tool's lowest point above the base plane (the planner's z,
       limits = z_stroke [0, 0.2] m of config/mr_401_600_third_axis.yaml); the quill link's frame
       is that lowest point. The forearm's underside is at 0.23 m (arm_bottom_z). -->
  <joint name="quill_joint" type="prismatic">
    <parent link="forearm"/>
    <child link="quill"/>
    <origin xyz="0.25 0 -0.25"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.2" effort="100" velocity="1.0"/>
  </joint>

  <link name="quill">
    <visual>
      <origin xyz="0 0 0.34"/>
      <geometry><cylinder radius="0.012" length="0.22"/></geometry>
      <material name="steel"/>
    </visual>
  </link>

  <!-- The tool (tool_radius 0.01 m): a vertical cylinder on the tip axis from its lowest point up
       to the arm's underside when the quill is at 0. -->
  <joint name="tool_joint" type="fixed">
    <parent link="quill"/>
    <child link="tool"/>
    <origin xyz="0 0 0"/>
  </joint>

  <link name="tool">
    <visual>
      <origin xyz="0 0 0.115"/>
      <geometry><cylinder radius="0.01" length="0.23"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.115"/>
      <geometry><cylinder radius="0.01" length="0.23"/></geometry>
    </collision>
  </link>
</robot>
