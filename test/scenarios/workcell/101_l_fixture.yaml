# An L-shaped fixture (a non-convex polygon, reflex corner at (0.47, -0.03)) in front of the
# arm, beyond the upper arm's reach: the forearm must fold to pass it.
robot:
  link_lengths: [0.30, 0.25]
  link_radii: [0.01, 0.01]
  joint_limits_deg: [[-150, 150], [-150, 150]]
grid: {step_deg: 3.0}
obstacles:
  - polygon: [[0.40, -0.12], [0.62, -0.12], [0.62, -0.03], [0.47, -0.03], [0.47, 0.20], [0.40, 0.20]]
start_deg: [-60.0, 60.0]
goal_deg: [60.0, -60.0]
