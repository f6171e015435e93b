# A pick-and-place cell: a conveyor along the right side (a long box), a part feeder behind
# the robot, two trays in front, a column, and a fence. Links with radii, 5 mm clearance.
robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.02, 0.015]
  joint_limits_deg: [[-120, 120], [-150, 150]]
grid: {step_deg: 2.0}
clearance: 0.005
obstacles:
  - box: {center: [0.50, 0.0], size: [0.12, 0.90], yaw_deg: 0}      # conveyor
  - box: {center: [-0.05, 0.47], size: [0.14, 0.10], yaw_deg: 15}    # part feeder
  - polygon: [[0.10, -0.50], [0.28, -0.50], [0.28, -0.38], [0.10, -0.38]]     # tray 1
  - polygon: [[-0.32, -0.38], [-0.16, -0.45], [-0.11, -0.33], [-0.27, -0.26]] # tray 2
  - {x: -0.30, y: 0.25, radius: 0.04}                                 # column
keep_in: [[-0.48, -0.62], [0.62, -0.62], [0.62, 0.62], [-0.48, 0.62]]
start_deg: [-60.0, 90.0]
goal_deg: [70.0, -80.0]
