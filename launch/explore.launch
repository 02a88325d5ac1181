<launch>
  <!-- Exploration by one robot: the mapping nodelets (launch/mapping.launch) plus
       roam/SsmiPlanner and roam/PathFollower in the same nodelet manager, so the planner
       reads the mapper's tree without copies. Inputs: the robot's labelled depth camera
       and tf (world -> robot_id/base_link -> robot_id/camera); output: robot_id/cmd_vel.
       With optimize_viewpoints:=true roam/ViewpointOptimizer joins them (Ch. 5): the
       planner's path goes to frontier_path instead of planned_path, the optimiser refines
       it by Alg. 4 (the planner's path, chosen by `objective`, is the initial trajectory)
       and publishes planned_path through the optimised viewpoints for the follower.
       With team_config set (a robot of a team, launch/team_sim.launch) roam/Consensus
       replaces roam/SsmiPlanner: it exchanges maps, plans and the ledger with the
       team (Ch. 6) and publishes planned_path, the robot's row of the team plan.
       Example: roslaunch roam explore.launch robot_id:=robot1 objective:=ssmi optimize_viewpoints:=true -->
  <arg name="robot_id" default="robot1" doc="robot namespace; frames robot_id/odom, robot_id/base_link, robot_id/camera"/>
  <arg name="classes" default="$(find roam)/config/classes_office.yaml" doc="class palette YAML"/>
  <arg name="mapping" default="true" doc="include launch/mapping.launch (false: the caller does, with its camera's topics)"/>
  <arg name="map_file" default="" doc="with mapping: the map persists in this file (mapping.launch's map_file)"/>
  <arg name="world_frame" default="world" doc="map frame"/>
  <arg name="objective" default="ssmi" doc="the planner's: 'ssmi', 'fsmi' or 'frontier'"/>
  <arg name="optimize_viewpoints" default="false" doc="refine the planner's path by gradient ascent on SE(3) (roam/ViewpointOptimizer)"/>
  <arg name="robot_radius" default="0.5" doc="[m] how far paths keep from obstacles (inflation of A*)"/>
  <arg name="footprint_radius" default="0.4" doc="[m] the base's own radius (safety check of every command)"/>
  <arg name="squeeze_radius" default="0.0"
       doc="[m] through gaps narrower than robot_radius allows, paths may squeeze down to this, e.g. footprint_radius + 0.05 (0: never)"/>
  <arg name="max_linear_speed" default="0.5" doc="[m/s]"/>
  <arg name="auto_start" default="true" doc="plan by itself once map and pose are known (else call ssmi_planner/plan)"/>
  <arg name="exploration_config" default="$(find roam)/config/exploration.yaml" doc="planner and follower parameters"/>
  <arg name="team_config" default="" doc="roam/Consensus parameters (config/team_sim.yaml); empty: one robot alone"/>
  <arg name="team_robots" default="[robot1, robot2, robot3]" doc="with team_config: YAML list of the team's robot ids"/>
  <arg name="team_file" default="" doc="with team_config: a team file (config/team_two_masters.yaml) naming the robots instead of team_robots"/>
  <arg name="wait_for_alignment" default="false" doc="with team_config: exchange nothing until robot_id/aligned (roam/AprilTagAligner)"/>
  <arg name="team_topology" default="full" doc="with team_config: 'full', 'hierarchical' or 'ring'"/>
  <arg name="team_mode" default="collaborative" doc="with team_config: 'collaborative', 'egocentric' or 'frontier'"/>

  <include if="$(arg mapping)" file="$(find roam)/launch/mapping.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="classes" value="$(arg classes)"/>
    <arg name="world_frame" value="$(arg world_frame)"/>
    <arg name="map_file" value="$(arg map_file)"/>
  </include>

  <group ns="$(arg robot_id)">
    <rosparam file="$(arg exploration_config)" command="load"/>
    <node if="$(eval team_config != '')" pkg="nodelet" type="nodelet" name="consensus"
          args="load roam/Consensus mapping_manager" output="screen">
      <rosparam file="$(arg team_config)" command="load"/>
      <rosparam if="$(eval team_file == '')" param="robots" subst_value="true">$(arg team_robots)</rosparam>
      <rosparam if="$(eval team_file != '')" file="$(arg team_file)" command="load"/>
      <param name="topology" value="$(arg team_topology)"/>
      <param name="mode" value="$(arg team_mode)"/>
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="wait_for_alignment" value="$(arg wait_for_alignment)"/>
    </node>
    <node if="$(eval team_config == '')" pkg="nodelet" type="nodelet" name="ssmi_planner"
          args="load roam/SsmiPlanner mapping_manager" output="screen">
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="objective" value="$(arg objective)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="squeeze_radius" value="$(arg squeeze_radius)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="auto_start" value="$(arg auto_start)"/>
      <remap from="planned_path" to="frontier_path" if="$(arg optimize_viewpoints)"/>
    </node>
    <node if="$(arg optimize_viewpoints)" pkg="nodelet" type="nodelet" name="viewpoint_optimizer"
          args="load roam/ViewpointOptimizer mapping_manager" output="screen">
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="squeeze_radius" value="$(arg squeeze_radius)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="path_follower" args="load roam/PathFollower mapping_manager" output="screen">
      <remap from="obstacle_cloud" to="semantic_cloud"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="squeeze_radius" value="$(arg squeeze_radius)"/>
      <param name="footprint_radius" value="$(arg footprint_radius)"/>
      <param name="max_linear_speed" value="$(arg max_linear_speed)"/>
    </node>
  </group>
</launch>
