<launch>
  <!-- Ground-truth metrics of the robots' maps (roam/GroundTruthMetrics): builds the world
       the robots are simulated in (give the same world args as to sim_robot.launch),
       scores <robot>/semantic_octomap of each of `robots` every `period` seconds and
       publishes <robot>/ground_truth_metrics; ground_truth_metrics/write_csv writes the
       newest max_kept_evaluations evaluations. Example:
       roslaunch roam ground_truth_metrics.launch robots:='[robot1, robot2]' csv_path:=/tmp/run.csv -->
  <arg name="robots" default="[robot1]" doc="YAML list of the robot ids whose maps are scored"/>
  <arg name="world" default="office" doc="'office', 'village' or a path to an OctoMap .bt / .ot file"/>
  <arg name="world_seed" default="0"/>
  <arg name="world_size" default="0" doc="[m] 0: 30 (office) / 100 (village)"/>
  <arg name="world_door_width" default="0.9" doc="[m] door openings of the office world"/>
  <arg name="class_rules" default="" doc="height rule file labelling a .bt / .ot world"/>
  <arg name="period" default="5.0" doc="[s] each robot's newest map is scored at most this often"/>
  <arg name="map_topic" default="semantic_octomap" doc="each robot's map topic under its namespace (a team's: team_octomap)"/>
  <arg name="csv_path" default="" doc="append every evaluation to this CSV file; empty: none"/>
  <arg name="max_kept_evaluations" default="10000" doc="write_csv writes the newest this many evaluations"/>
  <arg name="classes" doc="class palette YAML of the maps; default as in sim_robot.launch"
       default="$(eval find('roam') + '/config/classes_' + ('village' if arg('world') == 'village' else 'office') + '.yaml')"/>

  <node pkg="nodelet" type="nodelet" name="metrics_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="ground_truth_metrics" args="load roam/GroundTruthMetrics metrics_manager"
        output="screen">
    <rosparam file="$(arg classes)" command="load"/>
    <rosparam param="robots" subst_value="true">$(arg robots)</rosparam>
    <param name="world" value="$(arg world)"/>
    <param name="world_seed" value="$(arg world_seed)"/>
    <param name="world_size" value="$(arg world_size)"/>
    <param name="world_door_width" value="$(arg world_door_width)"/>
    <param name="class_rules" value="$(arg class_rules)"/>
    <param name="period" value="$(arg period)"/>
    <param name="csv_path" value="$(arg csv_path)"/>
    <param name="max_kept_evaluations" value="$(arg max_kept_evaluations)"/>
    <param name="map_topic" value="$(arg map_topic)"/>
  </node>
</launch>
