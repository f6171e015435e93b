# A post next to the base on +y blocks the upper arm near q1 = 90 deg for every q2: start and
# goal lie on either side of that wall in joint space, so there is no path.
robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.01, 0.01]
  joint_limits_deg: [[-120, 150], [-150, 150]]
grid: {step_deg: 3.0}
obstacles:
  - box: {center: [0.0, 0.22], size: [0.06, 0.08], yaw_deg: 0}
  - polygon: [[0.40, -0.30], [0.55, -0.30], [0.55, -0.10]]
start_deg: [30.0, 40.0]
goal_deg: [135.0, 0.0]
