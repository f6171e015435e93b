# scara_planner node parameters for the reference arm, SCARA MR-401-600 (private namespace).
# Angles in this file are in degrees (suffix _deg); the topics and the service use radians.

# --- Robot -------------------------------------------------------------------------------------
base_frame: base_link            # TF frame of the arm base (joint 1 axis); markers, C-space and trajectories use it
joint_names: [joint1, joint2]    # names in trajectories and joint_states; 2 distinct names matching the URDF
link_lengths: [0.35, 0.25]       # m, upper arm L1 and forearm L2 (axis to axis); each in (0, 1e6]
link_radii: [0.0, 0.0]           # m, half-width of each link, a link is a capsule; each in [0, 1e6]
joint_lower_limits_deg: [-120.0, -120.0]  # deg, q1 and q2 lower limits
joint_upper_limits_deg: [120.0, 120.0]    # deg, upper limits; upper - lower in (0, 360] per joint

# --- Grid and collision ------------------------------------------------------------------------
grid_step_deg: [6.0, 6.0]        # deg, cell size per joint (or one number for both); must divide each
                                 # joint range; at most 36e6 cells. 6 deg gives the reference 40 x 40 grid
cell_mode: conservative          # conservative: a cell is blocked when any configuration in it collides
                                 # (every path certified free); center: by its centre, moves checked exactly
clearance: 0.0                   # m, distance every link keeps from every circle, [0, 1e6]
max_obstacles: 10000             # circles accepted in one obstacles message, [0, 10000] (core kMaxObstacles);
                                 # a larger message is rejected with capacity_exceeded

# --- Search ------------------------------------------------------------------------------------
cost: joint_distance             # joint_distance (rad) | motion_time (s, uses max_velocity_deg_s)
corner_cutting: true             # true: diagonal grid moves allowed past blocked side cells (each move is still checked)
search: auto                     # auto | astar | jump_point: the grid search; auto = jump points where they
                                 # apply (conservative cells, corner cutting), else A*; same optimal cost
max_expansions: 0                # search expansion budget (cells for A*, jump points for jump_point), >= 0; 0 = unlimited (budget_exhausted when it runs out)
planning_timeout: 1.0            # s, (0, 60]; wall-clock limit of one whole plan, from the request's arrival
                                 # (search, shortening, blending, timing, sampling); stopped when it
                                 # elapses, the message naming the stage

# --- Trajectory (the core's layer: shortenPath -> blendPath -> timeParameterize, doc/trajectory.md)
max_velocity_deg_s: [90.0, 120.0]       # deg/s, per joint, > 0; never exceeded at any instant
max_acceleration_deg_s2: [180.0, 240.0] # deg/s^2, per joint, > 0; never exceeded at any instant
sample_period: 0.004             # s, (0, 1]; the published JointTrajectory has a point every sample_period
                                 # from 0 (positions, velocities, accelerations, time_from_start) plus
                                 # one exactly at the goal, at rest. 0.004 s = 250 Hz, a typical
                                 # joint_trajectory_controller rate (at most 1e6 points per trajectory)

# --- The third axis (Z, the quill with the tool; doc/ros.md "The third axis") ---------------------
# Without z_stroke the node plans in the plane exactly as without these parameters (two joints;
# obstacle heights only change the markers); the others are still checked.
# config/mr_401_600_third_axis.yaml (planner.launch third_axis:=true) sets z_stroke.
arm_bottom_z: 0.23               # m, [0, 1e6]; underside of both links above the base plane (the URDF's
                                 # forearm); an obstacle taller than this blocks the links
# z_stroke: [0.0, 0.2]           # m, [z_min, z_max] of the tool's lowest point (the Z joint), 0 <= z_min <=
                                 # z_max <= arm_bottom_z; when set, every plan is three-axis (start_z, goal_z)
tool_radius: 0.01                # m, >= 0; the tool, a vertical cylinder on the tip axis from its lowest point up to the arm
max_jerk_deg_s3: [3600.0, 4800.0]  # deg/s^3, per joint, > 0 (with z_stroke); default: max_acceleration_deg_s2 / 0.05 s
z_max_velocity_m_s: 1.0          # m/s, > 0 (with z_stroke); the reference arm class
z_max_acceleration_m_s2: 10.0    # m/s^2, > 0
z_max_jerk_m_s3: 200.0           # m/s^3, > 0
z_joint_name: quill_joint        # the Z joint's name in trajectories (the URDF's prismatic quill), not in joint_names

# --- Execution ---------------------------------------------------------------------------------
execute: false                   # true: simulate execution, publishing joint_states along each trajectory;
                                 # false: read the current configuration from joint_states
assume_trajectory_followed: false  # true/false; with execute false and no joint_states: true takes the last
                                 # published trajectory (evaluated now) as the arm's configuration and
                                 # replans when new obstacles block it; false answers an empty start with
                                 # no_current_state and never stops a published trajectory
execution: ""                    # simulated | controller | none; empty = from execute (true: simulated,
                                 # false: none). controller: every motion goes to the `command` topic
                                 # (a joint_trajectory_controller's, remap it) and joint_states are
                                 # checked against the tolerances below. none: move_to goals are refused
execution_rate: 50.0             # Hz, (0, 1000]; joint_states rate while simulating
initial_configuration_deg: [0.0, 0.0]   # deg, simulated configuration at start-up (execute: true); within limits
replan: true                     # true: when new obstacles block the rest of the trajectory being executed
                                 # (execute or assume_trajectory_followed), stop and replan from the
                                 # current configuration to the same goal
transform_timeout: 0.05          # s, (0, 10]; wait for the obstacles frame's transform to the base frame

# --- The move_to action (doc/ros.md) --------------------------------------------------------------
feedback_rate: 50.0              # Hz, (0, 1000]; move_to feedback while a goal runs (and how often it is checked)
start_tolerance: 0.01            # rad, [0, pi]; a goal's non-empty start may differ this much (per joint) from
                                 # the current configuration; the motion starts from the current one
path_tolerance: [0.1, 0.1]       # rad per joint, [0, pi] (0 = not checked); controller: |joint_states -
                                 # commanded| during the motion, else the goal aborts and the arm stops
goal_tolerance: [0.01, 0.01]     # rad per joint, [0, pi] (0 = not checked); controller: |joint_states - goal|
                                 # at the end
goal_time_tolerance: 0.5         # s, [0, 60]; controller: how long after the trajectory's end the arm may
                                 # take to come within goal_tolerance
joint_states_timeout: 0.5        # s, (0, 60]; controller: a goal aborts when joint_states stop for this long

# --- Visualisation -----------------------------------------------------------------------------
visualization_rate: 10.0         # Hz, (0, 100]; markers and cspace are republished at most this often, on change
obstacle_height: 0.3             # m, (0, 100]; drawn height of full-height obstacles (a finite height is drawn as it is)
max_obstacle_markers: 2000       # cylinders drawn, [0, 10000]; beyond it the ones nearest to the base are
                                 # drawn and a text marker says how many are not
arm_height: 0.3                  # m, height of the link plane in the markers (the URDF's joint 1 height)
arm_marker_poses: 8              # arm poses drawn along a plan, [2, 1000]
cspace_display_origin: [0.8, -0.5]  # m, base frame position of the C-space drawing's (q1, q2) = (lower, lower) corner
cspace_display_size: 1.0         # m, (0, 1000]; width of the C-space drawing along q1
