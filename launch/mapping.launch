<launch>
  <!-- Semantic mapping of one robot: labelled depth images -> labelled cloud
       (roam/SemanticCloud) -> semantic octree, rviz markers, projected map and services
       (roam/SemanticMapping), both nodelets in one manager in namespace robot_id.
       Example: roslaunch roam mapping.launch robot_id:=robot2 use_rgb:=true -->
  <arg name="robot_id" default="robot1" doc="robot namespace; frames are robot_id/odom, robot_id/base_link, ..."/>
  <arg name="depth_topic" default="camera/depth/image" doc="depth image (16UC1 mm or 32FC1 m), relative to robot_id"/>
  <arg name="labels_topic" default="camera/labels/image" doc="label image (mono8 / mono16 class ids)"/>
  <arg name="rgb_topic" default="camera/rgb/image" doc="colour image (rgb8 / bgr8), used when use_rgb"/>
  <arg name="camera_info_topic" default="camera/depth/camera_info" doc="camera_info of the depth image"/>
  <arg name="camera_frame" default="" doc="frame of the cloud; empty = the depth image's frame_id"/>
  <arg name="classes" default="$(find roam)/config/classes_office.yaml" doc="class palette YAML"/>
  <arg name="world_frame" default="world" doc="map frame"/>
  <arg name="use_rgb" default="false" doc="colour the cloud and the map from rgb_topic"/>
  <arg name="map_file" default=""
       doc="persist the map here (.ot): resume from it on start, autosave every autosave_period s, save on shutdown"/>
  <arg name="autosave_period" default="10.0" doc="[s] with map_file"/>

  <group ns="$(arg robot_id)">
    <!-- Defaults of both nodelets: sections semantic_cloud/ and semantic_mapping/. -->
    <rosparam file="$(find roam)/config/mapping.yaml" command="load"/>

    <node pkg="nodelet" type="nodelet" name="mapping_manager" args="manager" output="screen"/>

    <node pkg="nodelet" type="nodelet" name="semantic_cloud" args="load roam/SemanticCloud mapping_manager"
          output="screen">
      <remap from="depth/image" to="$(arg depth_topic)"/>
      <remap from="labels/image" to="$(arg labels_topic)"/>
      <remap from="rgb/image" to="$(arg rgb_topic)"/>
      <remap from="depth/camera_info" to="$(arg camera_info_topic)"/>
      <param name="use_rgb" value="$(arg use_rgb)"/>
      <param name="camera_frame" value="$(arg camera_frame)"/>
    </node>

    <node pkg="nodelet" type="nodelet" name="semantic_mapping" args="load roam/SemanticMapping mapping_manager"
          output="screen">
      <rosparam file="$(arg classes)" command="load"/>
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param if="$(eval map_file != '')" name="map_file" value="$(arg map_file)"/>
      <param if="$(eval map_file != '')" name="load_on_start" value="true"/>
      <param if="$(eval map_file != '')" name="save_on_shutdown" value="true"/>
      <param if="$(eval map_file != '')" name="autosave_period" value="$(arg autosave_period)"/>
    </node>
  </group>
</launch>
