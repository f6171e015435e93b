# Two boxes with a 4 cm gap between them on the +x axis; the forearm passes through the gap.
robot:
  link_lengths: [0.30, 0.25]
  link_radii: [0.0, 0.005]
  joint_limits_deg: [[-90, 90], [-150, 150]]
grid: {step_deg: 1.0}
obstacles:
  - box: {center: [0.42, 0.14], size: [0.12, 0.24], yaw_deg: 0}
  - box: {center: [0.42, -0.14], size: [0.12, 0.24], yaw_deg: 0}
  - box: {center: [0.0, 0.45], size: [0.60, 0.06], yaw_deg: 0}
start_deg: [-60.0, 120.0]
goal_deg: [0.0, 0.0]
