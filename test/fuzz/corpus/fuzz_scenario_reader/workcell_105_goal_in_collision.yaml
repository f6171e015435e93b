# The goal puts the tip inside a tray (a box): planning must report goal_in_collision.
robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.01, 0.01]
  joint_limits_deg: [[-120, 120], [-150, 150]]
grid: {step_deg: 2.0}
obstacles:
  - box: {center: [0.45, 0.20], size: [0.12, 0.12], yaw_deg: 10}
  - polygon: [[-0.20, 0.30], [-0.05, 0.35], [-0.12, 0.48]]
start_deg: [-30.0, 30.0]
goal_deg: [20.0, 20.0]
