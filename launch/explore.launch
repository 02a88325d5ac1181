<launch>
  <!-- Exploration by one robot: the mapping nodelets (launch/mapping.launch) plus
       roam/SsmiPlanner and roam/PathFollower in the same nodelet manager, so the planner
       reads the mapper's tree without copies. Inputs: the robot's labelled depth camera
       and tf (world -> robot_id/base_link -> robot_id/camera); output: robot_id/cmd_vel.
       Example: roslaunch roam explore.launch robot_id:=robot1 objective:=ssmi -->
  <arg name="robot_id" default="robot1" doc="robot namespace; frames robot_id/odom, robot_id/base_link, robot_id/camera"/>
  <arg name="classes" default="$(find roam)/config/classes_office.yaml" doc="class palette YAML"/>
  <arg name="world_frame" default="world" doc="map frame"/>
  <arg name="objective" default="ssmi" doc="'ssmi', 'fsmi' or 'frontier'"/>
  <arg name="robot_radius" default="0.5" doc="[m] how far paths keep from obstacles (inflation of A*)"/>
  <arg name="footprint_radius" default="0.4" doc="[m] the base's own radius (safety check of every command)"/>
  <arg name="max_linear_speed" default="0.5" doc="[m/s]"/>
  <arg name="auto_start" default="true" doc="plan by itself once map and pose are known (else call ssmi_planner/plan)"/>
  <arg name="exploration_config" default="$(find roam)/config/exploration.yaml" doc="planner and follower parameters"/>

  <include file="$(find roam)/launch/mapping.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="classes" value="$(arg classes)"/>
    <arg name="world_frame" value="$(arg world_frame)"/>
  </include>

  <group ns="$(arg robot_id)">
    <rosparam file="$(arg exploration_config)" command="load"/>
    <node pkg="nodelet" type="nodelet" name="ssmi_planner" args="load roam/SsmiPlanner mapping_manager" output="screen">
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="objective" value="$(arg objective)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="auto_start" value="$(arg auto_start)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="path_follower" args="load roam/PathFollower mapping_manager" output="screen">
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="max_linear_speed" value="$(arg max_linear_speed)"/>
    </node>
  </group>
</launch>
