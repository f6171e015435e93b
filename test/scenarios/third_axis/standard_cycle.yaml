# The standard SCARA cycle of the datasheets (25 mm up, 305 mm across, 25 mm down) with the
# reference arm (MR-401-600) and its default limits. The tip goes from (0.40, -0.1525) to
# (0.40, 0.1525) (elbow right, q2 > 0, IK of both ends); the joint-space straight line bows the
# tip out to x = 0.428 m at mid-way. A 25 mm box covers the middle of the move and leaves 20 mm
# free at each end, so the tool must be 25 mm up over it: Z rises within the first 20 mm of
# travel and descends within the last 20 mm. The links (underside 0.25 m) pass over the box.
robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [-120, 120]]
  arm_bottom_z: 0.25
  z_stroke: [0.0, 0.2]
  tool_radius: 0.0
grid: {step_deg: 2.0}
obstacles:
  # x from 0.37 to 0.45 m (the straight line and the tip's arc), y from -0.1325 to 0.1325 m.
  - box: {center: [0.41, 0.0], size: [0.08, 0.265], yaw_deg: 0}
    height: 0.025
start_deg: [-56.599465203, 90.570920965]
start_z: 0.0
goal_deg: [-14.860769614, 90.570920965]
goal_z: 0.0
sample_period_s: 0.001
