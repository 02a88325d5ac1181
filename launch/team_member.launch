<launch>
  <!-- One robot of a simulated team (launch/team_sim.launch): roam/SimRobot at its start
       pose (launch/sim_robot.launch) and its full stack, mapping, roam/Consensus and
       roam/PathFollower (launch/explore.launch with team_config); with team_file also
       roam_peer_sync (launch/peer_sync.launch). -->
  <arg name="robot_id"/>
  <arg name="start_x"/>
  <arg name="start_y"/>
  <arg name="start_yaw"/>
  <arg name="seed" doc="this robot's sensor noise"/>
  <arg name="world"/>
  <arg name="world_seed"/>
  <arg name="world_size"/>
  <arg name="world_door_width"/>
  <arg name="footprint_radius"/>
  <arg name="robot_radius"/>
  <arg name="team_config"/>
  <arg name="robots"/>
  <arg name="topology"/>
  <arg name="mode"/>
  <arg name="team_file" default="" doc="a team file: this robot is on its own master and peer sync runs beside it"/>
  <arg name="stack" default="sim"
       doc="'sim': mapping, roam/Consensus, roam/PathFollower (explore.launch), peer sync with team_file; 'robot': launch/robot.launch (the real robot's stack, platform jackal, needs team_file) with the simulator as its drivers"/>
  <arg name="map_dir" default="" doc="keep the robot's map in map_dir/robot_id_map.ot: a restarted robot resumes from it"/>

  <arg name="robot_stack" default="$(eval stack == 'robot')" doc="derived"/>
  <include file="$(find roam)/launch/sim_robot.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="world_seed" value="$(arg world_seed)"/>
    <arg name="world_size" value="$(arg world_size)"/>
    <arg name="world_door_width" value="$(arg world_door_width)"/>
    <arg name="footprint_radius" value="$(arg footprint_radius)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <!-- With robot.launch, its camera mount (config/jackal.yaml's) is published by it;
         the simulated camera sits there. -->
    <arg if="$(arg robot_stack)" name="publish_camera_mount" value="false"/>
    <arg if="$(arg robot_stack)" name="camera_x" value="0.18"/>
    <arg if="$(arg robot_stack)" name="camera_z" value="0.30"/>
    <arg if="$(arg robot_stack)" name="camera_pitch" value="0.1"/>
  </include>
  <include unless="$(arg robot_stack)" file="$(find roam)/launch/explore.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="classes" value="$(eval find('roam') + '/config/classes_' + ('village' if arg('world') == 'village' else 'office') + '.yaml')"/>
    <arg name="robot_radius" value="$(arg robot_radius)"/>
    <arg name="footprint_radius" value="$(arg footprint_radius)"/>
    <arg name="team_config" value="$(arg team_config)"/>
    <arg name="team_robots" value="$(arg robots)"/>
    <arg name="team_file" value="$(arg team_file)"/>
    <arg name="map_file" value="$(eval map_dir + '/' + robot_id + '_map.ot' if map_dir else '')"/>
    <arg name="team_topology" value="$(arg topology)"/>
    <arg name="team_mode" value="$(arg mode)"/>
  </include>
  <include if="$(arg robot_stack)" file="$(find roam)/launch/robot.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="team_file" value="$(arg team_file)"/>
    <arg name="platform" value="jackal"/>
    <arg name="classes" value="$(eval find('roam') + '/config/classes_' + ('village' if arg('world') == 'village' else 'office') + '.yaml')"/>
    <arg name="team_config" value="$(arg team_config)"/>
    <arg name="team_topology" value="$(arg topology)"/>
    <arg name="team_mode" value="$(arg mode)"/>
    <arg name="camera_frame" value="$(arg robot_id)/camera"/>
    <arg name="align" value="false"/>
    <arg name="map_file" value="$(eval map_dir + '/' + robot_id + '_map.ot' if map_dir else '')"/>
  </include>
  <include if="$(eval team_file != '' and stack != 'robot')" file="$(find roam)/launch/peer_sync.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="team_file" value="$(arg team_file)"/>
  </include>
</launch>
