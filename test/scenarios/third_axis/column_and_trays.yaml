# A cell where Jump (lift, move joint-interpolated, descend) fails at every gate height: a
# 0.5 m column (taller than the links' underside at 0.25 m) stands on the joint-space straight
# line from start to goal (q2 = 60 deg: the tip 0.522 m from the base, the column at mid-way,
# q1 = 0). Low trays lie beside it, turned to the radial direction 24.5 deg: a 30 mm tray inside
# (0.36 to 0.475 m from the base) and a 50 mm tray outside (0.567 to 0.66 m), each 0.25 m long.
# Kept off both trays the tool goes around a tray's end (about 1.17 s); over the inner tray,
# with the tool lifted to 30 mm only, the route is shorter (about 0.90 s).
robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [-120, 120]]
  arm_bottom_z: 0.25
  z_stroke: [0.0, 0.2]
  tool_radius: 0.01
grid: {step_deg: 2.0}
obstacles:
  - {x: 0.475, y: 0.2165, radius: 0.035, height: 0.5}
  - box: {center: [0.3799, 0.1731], size: [0.115, 0.25], yaw_deg: 24.5}
    height: 0.03
  - box: {center: [0.5583, 0.2544], size: [0.093, 0.25], yaw_deg: 24.5}
    height: 0.05
start_deg: [-60.0, 60.0]
start_z: 0.01
goal_deg: [60.0, 60.0]
goal_z: 0.01
sample_period_s: 0.001
