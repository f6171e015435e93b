# The reference arm with its Z axis: loaded on top of config/mr_401_600.yaml
# (planner.launch third_axis:=true). Every plan is then three-axis (sp::planThirdAxis): the
# request's start_z and goal_z must lie within z_stroke, and trajectories carry z_joint_name.
# The node plans and publishes three-axis trajectories but does not execute them: execution
# must be none (execute false) and assume_trajectory_followed false.
z_stroke: [0.0, 0.2]             # m, [z_min, z_max]: the URDF's quill_joint limits
