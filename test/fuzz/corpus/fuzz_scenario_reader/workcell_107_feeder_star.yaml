# A bowl feeder (star-shaped, non-convex polygon), a tray and a fence with a notch (an
# L-shaped, non-convex keep-in).
robot:
  link_lengths: [0.30, 0.28]
  link_radii: [0.012, 0.01]
  joint_limits_deg: [[-150, 150], [-150, 150]]
grid: {step_deg: 2.0}
obstacles:
  - polygon: [[0.40, 0.25], [0.36, 0.30], [0.38, 0.37], [0.32, 0.36], [0.28, 0.42], [0.26, 0.35],
              [0.20, 0.32], [0.26, 0.28], [0.25, 0.21], [0.31, 0.24], [0.36, 0.18]]
  - box: {center: [-0.30, -0.30], size: [0.18, 0.12], yaw_deg: -35}
keep_in: [[-0.62, -0.62], [0.62, -0.62], [0.62, 0.20], [0.15, 0.20], [0.15, 0.62], [-0.62, 0.62]]
start_deg: [-90.0, 45.0]
goal_deg: [100.0, -30.0]
