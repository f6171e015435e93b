# The straight arm's tip touches the fence exactly at the start (touching is not a collision,
# zero link radii); a box stands in the way.
robot:
  link_lengths: [0.30, 0.20]
  link_radii: [0.0, 0.0]
  joint_limits_deg: [[-150, 150], [-150, 150]]
grid: {step_deg: 3.0}
obstacles:
  - box: {center: [0.0, 0.35], size: [0.20, 0.10], yaw_deg: 0}
keep_in: [[-0.50, -0.45], [0.50, -0.45], [0.50, 0.45], [-0.50, 0.45]]
start_deg: [0.0, 0.0]
goal_deg: [135.0, -30.0]
