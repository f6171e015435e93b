# Rotated boxes around the arm, thick links and a 1 cm clearance.
robot:
  link_lengths: [0.40, 0.30]
  link_radii: [0.03, 0.025]
  joint_limits_deg: [[-150, 150], [-150, 150]]
grid: {step_deg: 3.0}
clearance: 0.01
obstacles:
  - box: {center: [0.45, 0.30], size: [0.16, 0.08], yaw_deg: 30}
  - box: {center: [-0.35, 0.40], size: [0.20, 0.10], yaw_deg: -20}
  - box: {center: [0.10, -0.55], size: [0.30, 0.06], yaw_deg: 75}
  - box: {center: [-0.50, -0.25], size: [0.10, 0.10], yaw_deg: 45}
start_deg: [0.0, 30.0]
goal_deg: [120.0, -60.0]
