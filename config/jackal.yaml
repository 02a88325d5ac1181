# Clearpath Jackal (0.508 x 0.430 m, up to 2.0 m/s). launch/robot.launch loads this file
# into the robot's namespace after launch/explore.launch, so these values replace that
# launch's defaults for the nodes it starts (/<robot_id>/consensus/..., path_follower/...).

consensus: &radii               # roam/Consensus: line 1's Alg. 3 and the A* through the own row
  footprint_radius: 0.34        # [m] half the diagonal of 0.508 x 0.430 m: the disc the base fits in
  robot_radius: 0.45            # [m] paths keep this far from obstacles: footprint + half a 0.2 m voxel

path_follower:                  # roam/PathFollower
  <<: *radii
  # 30 % of the top speed: obstacles reach the follower through projected_map, which the
  # mapper publishes once a second, so the base covers at most 0.6 m on a map a second old
  # (well inside ~check_distance 3 m), and 2 cm between 30 Hz frames keeps depth sharp.
  max_linear_speed: 0.6         # [m/s]
  # Turning smears the images and the tf at their stamps most: 1.2 rad/s is 2.3 degrees
  # per 30 Hz frame, against the camera's 87 degree view.
  max_angular_speed: 1.2        # [rad/s]

# base -> camera, a geometry_msgs/TransformStamped whose frames robot.launch sets (its
# base_frame and camera_frame args), published by tf2_ros static_transform_publisher.
# The camera frame is the depth image's optical frame (x right, y down, z forward). Here
# a camera on the front of the top plate, tilted down by 0.1 rad: rotation
# Rz(-pi/2) Rx(-pi/2 - 0.1). Measure your mount; every number needs its decimal point
# (the publisher reads doubles).
camera_mount:
  transform:
    translation: {x: 0.18, y: 0.0, z: 0.30}
    rotation: {x: -0.524365, y: 0.524365, z: -0.474386, w: 0.474386}
