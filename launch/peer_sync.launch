<launch>
  <!-- roam_peer_sync of one robot, on that robot's own master: the other robots'
       /<peer>/roam/*_out topics appear on it. Start it on every robot of the team file.
       Example: ROS_MASTER_URI=http://localhost:13312 roslaunch roam peer_sync.launch robot_id:=robot2 -->
  <arg name="robot_id" default="robot1" doc="this robot's id in the team file (its namespace)"/>
  <arg name="team_file" default="$(find roam)/config/team_two_masters.yaml" doc="YAML with team: [{id, master_uri}]"/>
  <arg name="link_timeout" default="3.0" doc="[s] silence of a peer master after which its topics are removed"/>

  <group ns="$(arg robot_id)">
    <node pkg="roam" type="roam_peer_sync" name="peer_sync" output="screen" required="true">
      <rosparam command="load" file="$(arg team_file)"/>
      <param name="robot_id" value="$(arg robot_id)"/>
      <param name="link_timeout" value="$(arg link_timeout)"/>
    </node>
  </group>
</launch>
