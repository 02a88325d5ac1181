<launch>
  <!-- The full stack of one real robot of a team, on that robot's own master, beside its
       drivers (base: tf robot_id/odom -> base_frame, cmd_vel; the RGB-D camera; the
       segmentation network's label image): mapping (launch/mapping.launch) with the
       camera's topics, roam/Consensus and roam/PathFollower (launch/explore.launch with
       team_file), roam_peer_sync (launch/peer_sync.launch), roam/AprilTagAligner
       (launch/april_tag_aligner.launch: world -> robot_id/odom) and the camera mount of
       config/<platform>.yaml. Consensus exchanges nothing until robot_id/aligned is true.
       Example: roslaunch roam robot.launch robot_id:=robot1 team_file:=/path/team.yaml platform:=jackal tag_size:=0.16 -->
  <arg name="robot_id" doc="this robot's id in the team file (its namespace and frame prefix)"/>
  <arg name="team_file" doc="YAML with team: [{id, master_uri}], the same on every robot (config/team_two_masters.yaml)"/>
  <arg name="platform" default="jackal" doc="'husky' or 'jackal': config/platform.yaml (radii, speeds, camera mount)"/>
  <arg name="classes" default="$(find roam)/config/classes_office.yaml" doc="the segmentation network's class palette"/>
  <arg name="team_config" default="$(find roam)/config/team_sim.yaml" doc="roam/Consensus parameters"/>
  <arg name="team_topology" default="full" doc="'full', 'hierarchical' or 'ring'"/>
  <arg name="team_mode" default="collaborative" doc="'collaborative', 'egocentric' or 'frontier'"/>
  <!-- The camera, topics relative to robot_id. -->
  <arg name="rgb_topic" default="camera/rgb/image" doc="colour image, rectified (the tag is found in it)"/>
  <arg name="rgb_info_topic" default="camera/rgb/camera_info" doc="its camera_info"/>
  <arg name="depth_topic" default="camera/depth/image" doc="depth image (16UC1 mm or 32FC1 m)"/>
  <arg name="depth_info_topic" default="camera/depth/camera_info" doc="camera_info of the depth image"/>
  <arg name="labels_topic" default="camera/labels/image" doc="label image registered to the depth image (class ids)"/>
  <arg name="base_frame" default="$(arg robot_id)/base_link"/>
  <arg name="camera_frame" default="$(arg robot_id)/camera" doc="optical frame of the depth image: the mount's child"/>
  <!-- The team's tag defines the world frame; tag_z is its centre's height, so z = 0 is the floor. -->
  <arg name="tag_family" default="tag36h11"/>
  <arg name="tag_id" default="0"/>
  <arg name="tag_size" default="0.3" doc="[m] outer edge of the black border"/>
  <arg name="tag_x" default="0.0"/>
  <arg name="tag_y" default="0.0"/>
  <arg name="tag_z" default="0.0"/>
  <arg name="tag_yaw" default="0.0" doc="[rad] direction the printed face looks in"/>
  <arg name="num_detections" default="10" doc="consistent sightings averaged"/>
  <arg name="align" default="true"
       doc="false: world -> robot_id/odom comes from elsewhere (a simulator, motion capture): no aligner, no waiting for it"/>
  <arg name="map_file" default="" doc="the map persists here (.ot): resumed on start, autosaved, saved on shutdown"/>

  <include file="$(find roam)/launch/mapping.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="classes" value="$(arg classes)"/>
    <arg name="depth_topic" value="$(arg depth_topic)"/>
    <arg name="labels_topic" value="$(arg labels_topic)"/>
    <arg name="camera_info_topic" value="$(arg depth_info_topic)"/>
    <arg name="camera_frame" value="$(arg camera_frame)"/>
    <arg name="map_file" value="$(arg map_file)"/>
  </include>
  <include file="$(find roam)/launch/explore.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="mapping" value="false"/>
    <arg name="team_config" value="$(arg team_config)"/>
    <arg name="team_file" value="$(arg team_file)"/>
    <arg name="team_topology" value="$(arg team_topology)"/>
    <arg name="team_mode" value="$(arg team_mode)"/>
    <arg name="wait_for_alignment" value="$(arg align)"/>
  </include>
  <group ns="$(arg robot_id)">
    <!-- After explore.launch, so the platform's radii and speeds replace its defaults. -->
    <rosparam file="$(find roam)/config/$(arg platform).yaml" command="load"/>
    <param name="consensus/base_frame" value="$(arg base_frame)"/>
    <param name="consensus/camera_frame" value="$(arg camera_frame)"/>
    <param name="path_follower/base_frame" value="$(arg base_frame)"/>
    <!-- tf2_ros's publisher reads the whole TransformStamped from robot_id/camera_mount. -->
    <param name="camera_mount/header/frame_id" value="$(arg base_frame)"/>
    <param name="camera_mount/child_frame_id" value="$(arg camera_frame)"/>
    <node pkg="tf2_ros" type="static_transform_publisher" name="camera_mount_publisher" args="camera_mount"/>
  </group>
  <include file="$(find roam)/launch/peer_sync.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="team_file" value="$(arg team_file)"/>
  </include>
  <include if="$(arg align)" file="$(find roam)/launch/april_tag_aligner.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="manager" value="mapping_manager"/>
    <arg name="image_topic" value="$(arg rgb_topic)"/>
    <arg name="camera_info_topic" value="$(arg rgb_info_topic)"/>
    <arg name="tag_family" value="$(arg tag_family)"/>
    <arg name="tag_id" value="$(arg tag_id)"/>
    <arg name="tag_size" value="$(arg tag_size)"/>
    <arg name="tag_x" value="$(arg tag_x)"/>
    <arg name="tag_y" value="$(arg tag_y)"/>
    <arg name="tag_z" value="$(arg tag_z)"/>
    <arg name="tag_yaw" value="$(arg tag_yaw)"/>
    <arg name="num_detections" value="$(arg num_detections)"/>
  </include>
</launch>
