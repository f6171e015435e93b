# Two conveyors (long boxes at an angle) either side of the arm; the goal reaches behind the lower
# conveyor, which no motion of the links can get around within the joint limits: no_path.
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
