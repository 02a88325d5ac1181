# Parameters of the exploration nodelets with their defaults (launch/explore.launch loads
# this file in the robot's namespace: /<robot_id>/ssmi_planner/..., /<robot_id>/viewpoint_optimizer/...,
# /<robot_id>/path_follower/...).
# The map's own parameters (resolution, sensor model, classes, projection band) are read
# from the mapping nodelet's section (config/mapping.yaml, semantic_mapping).

ssmi_planner:                   # roam/SsmiPlanner: Alg. 3 on the robot's semantic map
  objective: ssmi               # "ssmi" (semantic MI), "fsmi" (binary occupancy MI) or "frontier" (size / length)
  frontier_min_cells: 5         # smaller frontiers are noise
  robot_radius: 0.5             # [m] obstacles are inflated by it for A*
  squeeze_radius: 0.0           # [m] narrower gaps may be passed this far from obstacles (0: off), e.g. footprint_radius + 0.05
  pose_spacing: 1.0             # [m] viewpoints along a candidate path at which its information is counted
  terminal_cost: 1.0            # [m] q(X) of eq. 4.2, added to the path length
  min_goal_distance: 0.8        # [m] frontiers nearer the robot are the unseen ground around it
  max_approach_distance: 8.0    # [m] an unreachable frontier is approached to the nearest reachable cell this close
  shared_near_range: 1.0        # [m] ray overlaps this close to a viewpoint still count (eq. 4.5)
  look_around_spacing: 1.0      # [m] turn on the spot where nothing is reachable, at most once per place
  look_around_steps: 3          # headings of a look-around, equal turns adding up to one full turn
  give_up_after: 10.0           # [s] nothing reachable for this long after looking around: exploration done
  check_period: 1.0             # [s] how often the goal is checked (seen on the way: plan again)
  auto_start: true              # plan as soon as map, pose and camera mount are known (else wait for ~plan)
  sensor_type: pinhole          # candidate viewpoints' rays: "pinhole" or "lidar"
  camera_width: 160             # pinhole: image size and horizontal field of view [rad]
  camera_height: 120
  camera_fov: 1.5184            # 87 degrees
  pattern_columns: 32           # pixels used per viewpoint: columns x rows, spread evenly
  pattern_rows: 24
  sensor_max_range: 10.0        # [m] as the mapper's max_range
  map_topic: semantic_octomap   # the mapper's map: shared in-process, else this topic
  mapping_node: semantic_mapping  # whose private parameters describe the map

viewpoint_optimizer:            # roam/ViewpointOptimizer: Alg. 4 from the planner's frontier path (objective gradient)
  num_poses: 5                  # T, poses of the optimised trajectory (Sec. 5.5)
  min_path_length: 0.5          # [m] shorter frontier paths (turns on the spot) go to the follower as they are
  mode: exp2d                   # "exp2d" (planar fan through the projected map) or "exp3d" (sensor rays in the octree)
  information_objective: ssmi   # I(V) per ray: "ssmi" or "fsmi"
  num_orientations: 8           # |R|, headings of the viewpoint grid (Def. 4)
  planar_rays: 32               # exp2d: directions over the full circle, cast once per cell
  planar_fov: 1.5708            # exp2d: [rad] fan of a viewpoint (Sec. 5.5.1: 90 degrees)
  planar_range: 10.0            # exp2d: [m]
  xi_max: 2.0                   # neighbourhood radius of a pose in the metric of Gamma (5.14), Sec. 5.5
  gamma: [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]  # diag(Gamma) on [rho; theta]; Sec. 5.5's SE(2) diag(1, 1, 0.1) is its x, y, yaw part
  collision_weight: 5.0e-4      # gamma_c of (5.12), Sec. 5.5
  overlap_weight: 1.0           # gamma_q of (5.12), Sec. 5.5
  fov_diameter: 0.0             # [m] |F| of (5.11), the applicable field of view; delta_q = |F| + xi_max
  max_iterations: 50            # n_max of Alg. 4
  step_size: 10.0               # l of X <- X exp(l psi^)
  min_improvement: 1.0e-3       # Alg. 4 stops when an iteration raises f by less than 0.1%
  max_step: 0.5                 # [m] longest step of one pose per iteration (l psi in nats/m is unbounded)
  max_halvings: 4               # a step that lowers f is halved this often before Alg. 4 ends
  robot_radius: 0.5             # [m] inflation for the A* path from viewpoint to viewpoint
  squeeze_radius: 0.0           # [m] as ssmi_planner's
  max_shift: 1.0                # [m] a viewpoint too close to an obstacle moves at most this far to a driveable cell
  sensor_type: pinhole          # exp3d only: the sensor's rays (as ssmi_planner's), mounted at ~sensor_frame (tf)
  camera_width: 160
  camera_height: 120
  camera_fov: 1.5184
  pattern_columns: 16           # exp3d: 16 x 4 rays per viewpoint (every ray is cast per orientation, once)
  pattern_rows: 4
  sensor_max_range: 10.0
  map_topic: semantic_octomap   # the mapper's map: shared in-process, else this topic
  mapping_node: semantic_mapping  # whose private parameters describe the map

path_follower:                  # roam/PathFollower: pure pursuit along planned_path
  rate: 20.0                    # [Hz] control loop
  lookahead: 0.4                # [m] corners are cut by about 0.3 x lookahead
  max_linear_speed: 0.5         # [m/s]
  max_angular_speed: 1.0        # [rad/s]
  rotate_in_place_angle: 0.8    # [rad] a lookahead point farther off the heading: turn on the spot first
  angular_gain: 2.0             # [1/s] turning on the spot
  slow_down_distance: 0.8       # [m] speed ramps down near the goal
  min_linear_speed: 0.1         # [m/s]
  goal_tolerance: 0.25          # [m]
  yaw_tolerance: 0.1            # [rad]
  close_tracking_poses: 5       # where the lookahead's arc is not clear, track the path cell by cell for this many poses
  robot_radius: 0.5             # [m] inflation for blocked checks and local A*
  squeeze_radius: 0.0           # [m] as ssmi_planner's: blocked only where the path comes this close to an obstacle
  # footprint_radius:           # [m] the base's own radius; default robot_radius - 0.1
  footprint_padding: 0.05       # [m] each command must keep the footprint this much farther off obstacles
  safety_horizon: 0.6           # [s] each command must keep the footprint clear this long
  check_distance: 3.0           # [m] of path ahead checked against every new projected_map
  pose_timeout: 0.5             # [s] an older pose (tf) stops the robot
  stall_timeout: 2.0            # [s] driven forward without moving 5 cm for this long: stop, BLOCKED
  oscillation_timeout: 5.0      # [s] following a path without getting oscillation_distance anywhere for this long: stop, BLOCKED (0: off)
  oscillation_distance: 0.2     # [m]
  # Obstacle layer from obstacle_cloud (explore.launch: the labelled cloud the mapper reads):
  # thin things the map's voxels lose (a table top's edge, a door jamb's last centimetres).
  obstacle_min_z: 0.25          # [m] above the base frame's origin (the ground): lower points are the ground (range noise)
  obstacle_max_z: 1.2           # [m] higher points pass overhead (the robot's height, as projection_max_z)
  obstacle_max_range: 3.0       # [m] from the sensor, horizontally; farther points are left to the map
  obstacle_min_range: 0.2       # [m] from the sensor; nearer points are left out (a depth camera's minimum range)
  obstacle_lifetime: 20.0       # [s] a cell not seen again for this long is forgotten
  obstacle_min_scans: 2         # scans that must put a point into a 5 cm cell before it counts
  obstacle_vote_window: 1.0     # [s] ... each within this of the one before (noise-lifted floor points are rare events)
