robot: {link_lengths: [0.35, 0.25], joint_limits_deg: [[-120, 120], [-120, 120]]}
grid: {step_deg: 6.0}
obstacles:
  - polygon: [[0.3, 0.2], [0.4, 0.3], [0.4, 0.2], [0.3, 0.3]]
start_deg: [0, 0]
goal_deg: [60, 60]
