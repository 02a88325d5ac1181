# Parameters of the mapping nodelets with their defaults (launch/mapping.launch loads
# this file in the robot's namespace, so each section becomes the nodelet's private
# parameters: /<robot_id>/semantic_cloud/..., /<robot_id>/semantic_mapping/...).

semantic_cloud:                 # roam/SemanticCloud: depth + label (+ RGB) images -> labelled cloud
  decimation: 1                 # use every n-th pixel in u and v
  max_range: 10.0               # [m] along the pixel ray; farther depths are not hits
  missing_depth: skip           # pixel without depth: "skip" it, or "free_ray" (label-0 point at max_range)
  use_rgb: false                # also subscribe rgb/image (rgb8/bgr8) and colour the points
  camera_frame: ""              # frame_id of the cloud; "" = the depth image's frame_id
  queue_size: 10                # queue of each image subscriber and of the synchroniser

semantic_mapping:               # roam/SemanticMapping: labelled clouds + tf2 -> semantic octree
  world_frame: world            # map frame; clouds are transformed into it at their stamp
  resolution: 0.2               # [m] leaf voxel edge
  num_stored_classes: 3         # K_s, most likely classes stored per voxel (besides "others")
  insertion_mode: fast          # "fast" (end points grouped per voxel) or "exact" (per point)
  max_range: 10.0               # [m] rays are cut here (the end point is then not a hit)
  keyframe_min_translation: 0.0 # [m] integrate only clouds this far from the last integrated one's sensor pose,
  keyframe_min_rotation: 0.0    # [rad] or turned this far (KeyframeGate); both 0: every cloud
  sensor_model:                 # inverse sensor model (roam::SemanticSensorModel, eq. 3.7)
    prob_hit: 0.7               # occupancy of the cell at a ray's end point
    prob_miss: 0.4              # occupancy of a cell a ray passes through
    label_confidence: 0.8       # probability that an end point is of its labelled class
    clamp_min: -2.000028        # lower log-odds clamp of every class (probability 0.1192)
    clamp_max: 3.511031         # upper log-odds clamp of every class (probability 0.971)
    prior_occupancy: 0.5        # occupancy probability of unknown space and new voxels (h_0)
  projection_min_z: -0.5        # [m] lowest voxel centre height that projected_map considers
  projection_max_z: 1.2         # [m] highest voxel centre height that projected_map considers: the
                                #     robot's height (Husky / Jackal with sensors); lintels stay out
  projection_ground_z: 0.0      # [m] the ground: voxels wholly below it are never obstacles (noisy floor returns)
  projection_obstacle_occupancy: 0.75  # a voxel blocks its cell from this occupancy on (more than one hit)
  marker_colour: class          # occupied_cells_vis_array colours: "class" (palette) or "height"
  publish_rate: 1.0             # [Hz] map, markers, projected map and stats, when the map changed
  tf_timeout: 0.5               # [s] a cloud whose transform is still missing then is dropped
  compress_map: true            # zstd-compress the semantic_octomap payload
  queue_size: 5                 # clouds waiting for their transform
  map_file: ""                  # .ot where the map persists across restarts; "" none
  load_on_start: false          # resume from map_file
  save_on_shutdown: false       # save to map_file when unloaded
  autosave_period: 0.0          # [s] save to map_file this often when changed; 0 never
