robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.01, 0.02]
  joint_limits_deg: [[-180, 180], [-150, 90]]
grid:
  step_deg: [10.0, 7.5]
obstacles:
  - {x: 0.35, y: 0.40, radius: 0.08}
  - {x: 0.0, y: 1.0, radius: 0.0}
  - {x: 1000000, y: -1000000, radius: 1000000}
start_deg: [-175, -145]
goal_deg: [175, 85]
clearance: 0.005
limits:
  max_velocity_deg_s: [360, 540]
  max_acceleration_deg_s2: [3000, 4000]
  max_jerk_deg_s3: [50000, 60000]
cost: motion_time
sample_period_s: 0.004
