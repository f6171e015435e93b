# Only a fence: a rectangle that cuts off the arm's full reach on two sides.
robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.015, 0.01]
  joint_limits_deg: [[-180, 180], [-150, 150]]
grid: {step_deg: 3.0}
obstacles: []
keep_in: [[-0.40, -0.62], [0.50, -0.62], [0.50, 0.62], [-0.40, 0.62]]
start_deg: [-150.0, 90.0]
goal_deg: [150.0, -90.0]
