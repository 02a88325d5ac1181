<launch>
  <!-- One simulated robot (roam/SimRobot): a labelled voxel world, a differential drive
       driven by robot_id/cmd_vel, odom, tf, ground truth and the RGB-D-semantic camera
       (robot_id/camera/{depth,labels,rgb}/image, camera/depth/camera_info), in a nodelet
       manager in namespace robot_id. The world is built inside each robot's nodelet.
       Example: roslaunch roam sim_robot.launch robot_id:=robot2 world:=village start_y:=1.5 -->
  <arg name="robot_id" default="robot1" doc="robot namespace; frames robot_id/odom, robot_id/base_link, robot_id/camera"/>
  <arg name="world" default="office" doc="'office', 'village' or a path to an OctoMap .bt / .ot file"/>
  <arg name="world_seed" default="0" doc="seed of the procedural world (the same for every robot of a team)"/>
  <arg name="world_size" default="0" doc="[m] edge of the procedural world; 0: 30 (office) / 100 (village)"/>
  <arg name="world_door_width" default="0.9" doc="[m] door openings of the office world"/>
  <arg name="footprint_radius" default="0.5" doc="[m] the base's collision circle (Husky 0.5, Jackal 0.35)"/>
  <arg name="class_rules" default="" doc="height rule file labelling a .bt / .ot world; empty: floor / wall / ceiling"/>
  <arg name="seed" default="1" doc="seed of this robot's sensor noise"/>
  <arg name="start_x" default="0.0"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="odom_offset_x" default="0.0" doc="world -> robot_id/odom transform (to test frame alignment)"/>
  <arg name="odom_offset_y" default="0.0"/>
  <arg name="odom_offset_yaw" default="0.0"/>
  <arg name="tag_id" default="-1" doc="tag36h11 AprilTag in the world; -1: none"/>
  <arg name="tag_size" default="0.3" doc="[m] outer edge of its black border"/>
  <arg name="tag_x" default="0.0" doc="[m] centre of the tag"/>
  <arg name="tag_y" default="0.0"/>
  <arg name="tag_z" default="0.5"/>
  <arg name="tag_yaw" default="0.0" doc="[rad] direction its printed face looks in"/>
  <arg name="align" default="false"
       doc="true: the robot does not publish world -> robot_id/odom; roam/AprilTagAligner finds it from the tag"/>
  <arg name="num_detections" default="10" doc="sightings the aligner averages (align:=true)"/>
  <arg name="camera_width" default="160" doc="[pixels]"/>
  <arg name="camera_height" default="120" doc="[pixels]"/>
  <arg name="camera_rate" default="10" doc="[Hz] camera frames"/>
  <arg name="camera_x" default="0.2" doc="[m] camera ahead of the base centre"/>
  <arg name="camera_z" default="0.5" doc="[m] camera above the ground"/>
  <arg name="camera_pitch" default="0.1" doc="[rad] downward tilt of the camera"/>
  <arg name="publish_camera_mount" default="true"
       doc="false: tf robot_id/base_link -> robot_id/camera comes from elsewhere (launch/robot.launch)"/>
  <arg name="aligner" default="$(arg align)"
       doc="with align: start roam/AprilTagAligner here (false: launch/robot.launch runs it)"/>
  <arg name="classes" doc="class palette YAML; default: classes_village.yaml for the village, classes_office.yaml otherwise"
       default="$(eval find('roam') + '/config/classes_' + ('village' if arg('world') == 'village' else 'office') + '.yaml')"/>

  <group ns="$(arg robot_id)">
    <node pkg="nodelet" type="nodelet" name="sim_manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="sim_robot" args="load roam/SimRobot sim_manager" output="screen">
      <rosparam file="$(arg classes)" command="load"/>
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world" value="$(arg world)"/>
      <param name="world_seed" value="$(arg world_seed)"/>
      <param name="world_size" value="$(arg world_size)"/>
      <param name="world_door_width" value="$(arg world_door_width)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="class_rules" value="$(arg class_rules)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="start_x" value="$(arg start_x)"/>
      <param name="start_y" value="$(arg start_y)"/>
      <param name="start_yaw" value="$(arg start_yaw)"/>
      <param name="odom_offset_x" value="$(arg odom_offset_x)"/>
      <param name="odom_offset_y" value="$(arg odom_offset_y)"/>
      <param name="odom_offset_yaw" value="$(arg odom_offset_yaw)"/>
      <param name="camera_width" value="$(arg camera_width)"/>
      <param name="camera_height" value="$(arg camera_height)"/>
      <param name="camera_rate" value="$(arg camera_rate)"/>
      <param name="camera_x" value="$(arg camera_x)"/>
      <param name="camera_z" value="$(arg camera_z)"/>
      <param name="camera_pitch" value="$(arg camera_pitch)"/>
      <param name="publish_camera_mount" value="$(arg publish_camera_mount)"/>
      <param name="tag_id" value="$(arg tag_id)"/>
      <param name="tag_size" value="$(arg tag_size)"/>
      <param name="tag_x" value="$(arg tag_x)"/>
      <param name="tag_y" value="$(arg tag_y)"/>
      <param name="tag_z" value="$(arg tag_z)"/>
      <param name="tag_yaw" value="$(arg tag_yaw)"/>
      <param name="publish_world_to_odom" value="$(eval not arg('align'))"/>
    </node>
  </group>
  <!-- The simulated tag is the world's: the aligner knows its true pose, as a team
       knows where it hung its tag. -->
  <include if="$(eval align and aligner)" file="$(find roam)/launch/april_tag_aligner.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="manager" value="sim_manager"/>
    <arg name="tag_id" value="$(arg tag_id)"/>
    <arg name="tag_size" value="$(arg tag_size)"/>
    <arg name="tag_x" value="$(arg tag_x)"/>
    <arg name="tag_y" value="$(arg tag_y)"/>
    <arg name="tag_z" value="$(arg tag_z)"/>
    <arg name="tag_yaw" value="$(arg tag_yaw)"/>
    <arg name="num_detections" value="$(arg num_detections)"/>
  </include>
</launch>
