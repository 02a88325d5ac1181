<launch>
  <!-- A simulated team on one master (Ch. 6): `robots` robots (1..6) robot1 .. robotN in
       the same world, each in its namespace with its own full stack (launch/team_member.launch:
       simulator, mapping, roam/Consensus, roam/PathFollower), starting at different poses
       on the office's two crossing corridors (x = 0 and y = 0). The consensus nodes talk
       over /robotJ/roam/* with the neighbours of `topology`. With team_file and only:=robotN,
       just robotN starts, on its own master, with roam_peer_sync bringing the other
       robots' /robotJ/roam/*_out from their masters (what scripts/team does with a master per robot).
       Example: roslaunch roam team_sim.launch robots:=4 topology:=ring mode:=egocentric -->
  <arg name="robots" default="3" doc="team size, 1..6"/>
  <arg name="topology" default="full" doc="'full', 'hierarchical' or 'ring' (Fig. 6.8)"/>
  <arg name="mode" default="collaborative" doc="'collaborative', 'egocentric' or 'frontier' (Sec. 6.6.2)"/>
  <arg name="team_config" default="$(find roam)/config/team_sim.yaml" doc="roam/Consensus parameters"/>
  <arg name="world" default="office"/>
  <arg name="world_seed" default="0"/>
  <arg name="world_size" default="12.0" doc="[m]"/>
  <arg name="world_door_width" default="2.0" doc="[m] office doors (scripts/explore's default)"/>
  <arg name="footprint_radius" default="0.3" doc="[m] the simulated base (Jackal class)"/>
  <arg name="robot_radius" default="0.45" doc="[m] how far paths keep from obstacles"/>
  <arg name="only" default="" doc="start just this robot (a multi-master team: scripts/team --multimaster runs one per master)"/>
  <arg name="stack" default="sim"
       doc="'robot': each robot runs launch/robot.launch with the simulator as its drivers (with team_file; team_member.launch)"/>
  <arg name="map_dir" default="" doc="each robot keeps its map in map_dir/robotN_map.ot and resumes from it when restarted"/>
  <arg name="team_file" default="" doc="YAML with team: [{id, master_uri}]: each robot on its own master, with roam_peer_sync"/>
  <arg name="team" default="$(eval '[' + ', '.join('robot%d' % (i + 1) for i in range(int(arg('robots')))) + ']')"
       doc="derived: the robot ids"/>

  <!-- Start poses: robot1 at the crossing, the others along the corridors, facing away. -->
  <include if="$(eval arg('only') in ('', 'robot1'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot1"/> <arg name="seed" value="1"/>
    <arg name="start_x" value="0.0"/> <arg name="start_y" value="0.0"/> <arg name="start_yaw" value="0.0"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
  <include if="$(eval int(arg('robots')) >= 2 and arg('only') in ('', 'robot2'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot2"/> <arg name="seed" value="2"/>
    <arg name="start_x" value="-2.0"/> <arg name="start_y" value="0.0"/> <arg name="start_yaw" value="3.1416"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
  <include if="$(eval int(arg('robots')) >= 3 and arg('only') in ('', 'robot3'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot3"/> <arg name="seed" value="3"/>
    <arg name="start_x" value="0.0"/> <arg name="start_y" value="2.0"/> <arg name="start_yaw" value="1.5708"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
  <include if="$(eval int(arg('robots')) >= 4 and arg('only') in ('', 'robot4'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot4"/> <arg name="seed" value="4"/>
    <arg name="start_x" value="0.0"/> <arg name="start_y" value="-2.0"/> <arg name="start_yaw" value="-1.5708"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
  <include if="$(eval int(arg('robots')) >= 5 and arg('only') in ('', 'robot5'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot5"/> <arg name="seed" value="5"/>
    <arg name="start_x" value="4.0"/> <arg name="start_y" value="0.0"/> <arg name="start_yaw" value="0.0"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
  <include if="$(eval int(arg('robots')) >= 6 and arg('only') in ('', 'robot6'))" file="$(find roam)/launch/team_member.launch" pass_all_args="true">
    <arg name="robot_id" value="robot6"/> <arg name="seed" value="6"/>
    <arg name="start_x" value="-4.0"/> <arg name="start_y" value="0.0"/> <arg name="start_yaw" value="3.1416"/>
    <arg name="robots" value="$(arg team)"/>
  </include>
</launch>
