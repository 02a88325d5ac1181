<library path="lib/libroam_semantic_octomap_nodelets">
  <class name="roam/SemanticCloud" type="roam::SemanticCloudNodelet" base_class_type="nodelet::Nodelet">
    <description>Depth image + label image (+ RGB) + camera_info to a labelled PointCloud2 (x y z rgb label).</description>
  </class>
  <class name="roam/SemanticMapping" type="roam::SemanticMappingNodelet" base_class_type="nodelet::Nodelet">
    <description>Labelled clouds and tf to a semantic octree; publishes map, markers, projected map and statistics.</description>
  </class>
</library>
<library path="lib/libroam_ssmi_planner_nodelets">
  <class name="roam/SsmiPlanner" type="roam::SsmiPlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Single-robot exploration (Alg. 3): frontiers of the projected map, A* paths, semantic mutual information along each; publishes the best path, its goal, scored frontiers and exploration_done.</description>
  </class>
  <class name="roam/ViewpointOptimizer" type="roam::ViewpointOptimizerNodelet" base_class_type="nodelet::Nodelet">
    <description>Alg. 4: gradient ascent on SE(3) from the planner's frontier path (frontier_path); publishes optimized_viewpoints, a collision-free planned_path through them (A*), viewpoint_diagnostics and viewpoint_markers.</description>
  </class>
  <class name="roam/PathFollower" type="roam::PathFollowerNodelet" base_class_type="nodelet::Nodelet">
    <description>Pure pursuit along planned_path to cmd_vel for a differential drive, with A* re-planning around newly mapped obstacles; reports follower_status.</description>
  </class>
</library>
<library path="lib/libroam_consensus_nodelets">
  <class name="roam/Consensus" type="roam::ConsensusNodelet" base_class_type="nodelet::Nodelet">
    <description>The robot's network edge (Ch. 6): sends its map, team plan, ledger and pose to its neighbours and receives theirs (team ids and sizes checked), runs map consensus (Alg. 6) into the team map (team_octomap), the ledger (Alg. 8) and team planning (Alg. 7), and publishes its own row as planned_path.</description>
  </class>
</library>
<library path="lib/libroam_sim_nodelets">
  <class name="roam/SimRobot" type="roam::SimRobotNodelet" base_class_type="nodelet::Nodelet">
    <description>One simulated robot: a labelled voxel world, a differential drive driven by cmd_vel, odom, tf, ground truth and an RGB-D-semantic camera (depth, labels, RGB with AprilTag, camera_info).</description>
  </class>
  <class name="roam/GroundTruthMetrics" type="roam::GroundTruthMetricsNodelet" base_class_type="nodelet::Nodelet">
    <description>The robots' semantic maps scored against the simulated world: coverage, per-class precision / recall, normalised entropy; published per robot and written to CSV.</description>
  </class>
</library>
<library path="lib/libroam_alignment_nodelets">
  <class name="roam/AprilTagAligner" type="roam::AprilTagAlignerNodelet" base_class_type="nodelet::Nodelet">
    <description>World-frame alignment (Sec. 6.6.3): detects the configured AprilTag in the RGB image (libapriltag), averages N consistent sightings and publishes tf world -> robot_id/odom, a latched aligned flag and the service ~realign.</description>
  </class>
</library>
