# Clearpath Husky (0.990 x 0.670 m, up to 1.0 m/s). launch/robot.launch loads this file
# into the robot's namespace after launch/explore.launch, so these values replace that
# launch's defaults for the nodes it starts (/<robot_id>/consensus/..., path_follower/...).

consensus: &radii               # roam/Consensus: line 1's Alg. 3 and the A* through the own row
  footprint_radius: 0.60        # [m] half the diagonal of 0.990 x 0.670 m: the disc the base fits in
  robot_radius: 0.70            # [m] paths keep this far from obstacles: footprint + half a 0.2 m voxel;
                                #     doorways narrower than 1.4 m are not planned through

path_follower:                  # roam/PathFollower
  <<: *radii
  # Half the top speed: obstacles reach the follower through projected_map, which the
  # mapper publishes once a second, so the base covers at most 0.5 m on a map a second
  # old, and the 50 kg skid-steered base needs more room to stop than a Jackal.
  max_linear_speed: 0.5         # [m/s]
  # The long skid-steered base slides and jerks the camera when turning fast, smearing
  # the images and the tf at their stamps: 0.8 rad/s is 1.5 degrees per 30 Hz frame.
  max_angular_speed: 0.8        # [rad/s]

# base -> camera, a geometry_msgs/TransformStamped whose frames robot.launch sets (its
# base_frame and camera_frame args), published by tf2_ros static_transform_publisher.
# The camera frame is the depth image's optical frame (x right, y down, z forward). Here
# a camera on a mast at the front of the top rails, tilted down by 0.15 rad to see the
# ground ahead of the longer base: rotation Rz(-pi/2) Rx(-pi/2 - 0.15). Measure your
# mount; every number needs its decimal point (the publisher reads doubles).
camera_mount:
  transform:
    translation: {x: 0.35, y: 0.0, z: 0.65}
    rotation: {x: -0.536059, y: 0.536059, z: -0.461130, w: 0.461130}
