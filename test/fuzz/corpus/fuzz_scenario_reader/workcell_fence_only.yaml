robot: {link_lengths: [0.35, 0.25], link_radii: [0.01, 0.01], joint_limits_deg: [[-120, 120], [-120, 120]]}
grid: {step_deg: 6.0}
obstacles: []
keep_in: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, 0.1], [-0.2, 0.1], [-0.2, -0.1], [-0.5, -0.1]]
start_deg: [0, 0]
goal_deg: [60, 60]
