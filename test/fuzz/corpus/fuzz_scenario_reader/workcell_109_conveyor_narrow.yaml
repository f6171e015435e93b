# Two conveyors (long boxes at an angle) leave a narrow lane for the arm, links with radii.
robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.02, 0.015]
  joint_limits_deg: [[-120, 120], [-150, 150]]
grid: {step_deg: 1.0}
obstacles:
  - box: {center: [0.35, 0.32], size: [0.70, 0.10], yaw_deg: 20}
  - box: {center: [0.35, -0.32], size: [0.70, 0.10], yaw_deg: -20}
start_deg: [0.0, 0.0]
goal_deg: [-100.0, 100.0]
