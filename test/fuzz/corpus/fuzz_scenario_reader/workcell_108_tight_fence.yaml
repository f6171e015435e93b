# A tight fence close to the base on one side: the arm must fold to turn past it.
robot:
  link_lengths: [0.30, 0.25]
  link_radii: [0.0, 0.0]
  joint_limits_deg: [[-180, 180], [-150, 150]]
grid: {step_deg: 2.0}
obstacles:
  - {x: 0.0, y: -0.45, radius: 0.05}
keep_in: [[-0.60, -0.60], [0.60, -0.60], [0.60, 0.60], [-0.60, 0.60], [-0.60, 0.10], [-0.32, 0.10], [-0.32, -0.10], [-0.60, -0.10]]
start_deg: [150.0, 20.0]
goal_deg: [-150.0, -20.0]
