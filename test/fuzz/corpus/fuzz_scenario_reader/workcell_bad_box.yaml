robot: {link_lengths: [0.35, 0.25], joint_limits_deg: [[-120, 120], [-120, 120]]}
grid: {step_deg: 6.0}
obstacles:
  - box: {center: [0.3, 0.2], size: [0.0, -0.1], yaw_deg: .nan}
  - polygon: [[0.3, 0.2], [0.3, 0.2], [0.4, 0.3]]
keep_in: [[-1, -1], [1, -1]]
start_deg: [0, 0]
goal_deg: [60, 60]
