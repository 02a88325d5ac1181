<launch>
  <!-- roam/AprilTagAligner for one robot (namespace robot_id): detects the team's tag in
       robot_id/camera/rgb/image (+ camera/rgb/camera_info), averages num_detections
       consistent sightings and publishes tf world -> robot_id/odom, robot_id/aligned
       (std_msgs/Bool, latched) and the service robot_id/april_tag_aligner/realign.
       manager: a nodelet manager in the namespace to load into; empty: its own.
       tag_x/y/z/yaw: the tag's pose in the world (upright, face looking along yaw); all
       zeros make the tag the world. Example (beside a robot's camera driver):
       roslaunch roam april_tag_aligner.launch robot_id:=robot1 tag_id:=0 tag_size:=0.16 -->
  <arg name="robot_id" default="robot1"/>
  <arg name="manager" default="" doc="nodelet manager in namespace robot_id; empty: start aligner_manager"/>
  <arg name="tag_family" default="tag36h11"/>
  <arg name="tag_id" default="0"/>
  <arg name="tag_size" default="0.3" doc="[m] outer edge of the black border"/>
  <arg name="tag_x" default="0.0"/>
  <arg name="tag_y" default="0.0"/>
  <arg name="tag_z" default="0.0"/>
  <arg name="tag_yaw" default="0.0" doc="[rad] direction the printed face looks in"/>
  <arg name="num_detections" default="10" doc="N consistent sightings averaged"/>
  <arg name="max_position_deviation" default="0.05" doc="[m] of a sighting's world -> odom from the mean"/>
  <arg name="max_angle_deviation" default="0.035" doc="[rad]"/>
  <arg name="camera" default="camera/rgb" doc="namespace of the RGB camera's image and camera_info"/>
  <arg name="image_topic" default="$(arg camera)/image" doc="the RGB image (a driver's e.g. camera/color/image_raw)"/>
  <arg name="camera_info_topic" default="$(arg camera)/camera_info" doc="its camera_info"/>

  <group ns="$(arg robot_id)">
    <node if="$(eval manager == '')" pkg="nodelet" type="nodelet" name="aligner_manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="april_tag_aligner" output="screen"
          args="$(eval 'load roam/AprilTagAligner ' + (manager if manager != '' else 'aligner_manager'))">
      <remap from="camera/rgb/image" to="$(arg image_topic)"/>
      <remap from="camera/rgb/camera_info" to="$(arg camera_info_topic)"/>
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="tag_family" value="$(arg tag_family)"/>
      <param name="tag_id" value="$(arg tag_id)"/>
      <param name="tag_size" value="$(arg tag_size)"/>
      <param name="tag_x" value="$(arg tag_x)"/>
      <param name="tag_y" value="$(arg tag_y)"/>
      <param name="tag_z" value="$(arg tag_z)"/>
      <param name="tag_yaw" value="$(arg tag_yaw)"/>
      <param name="num_detections" value="$(arg num_detections)"/>
      <param name="max_position_deviation" value="$(arg max_position_deviation)"/>
      <param name="max_angle_deviation" value="$(arg max_angle_deviation)"/>
    </node>
  </group>
</launch>
