# Parameters of the exploration nodelets with their defaults (launch/explore.launch loads
# this file in the robot's namespace: /<robot_id>/ssmi_planner/..., /<robot_id>/path_follower/...).
# The map's own parameters (resolution, sensor model, classes, projection band) are read
# from the mapping nodelet's section (config/mapping.yaml, semantic_mapping).

ssmi_planner:                   # roam/SsmiPlanner: Alg. 3 on the robot's semantic map
  objective: ssmi               # "ssmi" (semantic MI), "fsmi" (binary occupancy MI) or "frontier" (size / length)
  frontier_min_cells: 5         # smaller frontiers are noise
  robot_radius: 0.5             # [m] obstacles are inflated by it for A*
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
  robot_radius: 0.5             # [m] inflation for blocked checks and local A*
  # footprint_radius:           # [m] the base's own radius; default robot_radius - 0.1
  safety_horizon: 0.6           # [s] each command must keep the footprint clear this long
  check_distance: 3.0           # [m] of path ahead checked against every new projected_map
  pose_timeout: 0.5             # [s] an older pose (tf) stops the robot
  stall_timeout: 2.0            # [s] driven forward without moving 5 cm for this long: stop, BLOCKED
