# Integration tests of the package (rostest with recorded bags) and the generator of
# those bags. Added by the top-level CMakeLists.txt after every component.
get_filename_component(ROAM_REPOSITORY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. REALPATH)

# rosrun roam make_mapping_bag [output.bag]: writes test/bags/mapping_room.bag (the
# office room of semantic_octomap/tools/synthetic_scene.h seen from a turning robot).
add_executable(make_mapping_bag tools/make_mapping_bag.cpp)
target_include_directories(make_mapping_bag PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(make_mapping_bag roam_synthetic_scene ${catkin_LIBRARIES})
target_compile_definitions(make_mapping_bag PRIVATE ROAM_REPOSITORY_DIR="${ROAM_REPOSITORY_DIR}")
set_target_properties(make_mapping_bag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS make_mapping_bag RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # scripts/report.py (the demo report, python3-matplotlib) on test/fixtures/report/.
  catkin_add_gtest(roam_report_script_test report_script_test.cpp)
  target_include_directories(roam_report_script_test PRIVATE ${ROAM_REPOSITORY_DIR}/semantic_octomap/test)
  target_link_libraries(roam_report_script_test GTest::gtest_main)
  target_compile_definitions(roam_report_script_test PRIVATE ROAM_REPOSITORY_DIR="${ROAM_REPOSITORY_DIR}")
  # scripts/experiments_report.py (scripts/experiments' aggregation) on test/fixtures/experiments/.
  catkin_add_gtest(roam_experiments_report_script_test experiments_report_script_test.cpp)
  target_include_directories(roam_experiments_report_script_test PRIVATE ${ROAM_REPOSITORY_DIR}/semantic_octomap/test)
  target_link_libraries(roam_experiments_report_script_test GTest::gtest_main)
  target_compile_definitions(roam_experiments_report_script_test PRIVATE ROAM_REPOSITORY_DIR="${ROAM_REPOSITORY_DIR}")
  find_package(rostest REQUIRED)
  # launch/mapping.launch with both nodelets, fed with test/bags/mapping_room.bag.
  add_rostest_gtest(roam_mapping_test mapping.test mapping_test.cpp)
  target_include_directories(roam_mapping_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_mapping_test ${catkin_LIBRARIES} roam_semantic_octomap roam_synthetic_scene)
  target_compile_definitions(roam_mapping_test PRIVATE ROAM_REPOSITORY_DIR="${ROAM_REPOSITORY_DIR}")
  add_dependencies(roam_mapping_test ${roam_EXPORTED_TARGETS})
  # launch/sim_robot.launch (roam/SimRobot) in the office world: images, tf, cmd_vel, odom.
  add_rostest_gtest(roam_sim_robot_test sim_robot.test sim_robot_test.cpp)
  target_include_directories(roam_sim_robot_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_sim_robot_test ${catkin_LIBRARIES})
  add_dependencies(roam_sim_robot_test roam_sim_nodelets)
  # launch/sim_robot.launch align:=true (roam/SimRobot + roam/AprilTagAligner): three
  # robots with wrong odom offsets, two of them facing the tag.
  add_rostest_gtest(roam_april_tag_aligner_test april_tag_aligner.test april_tag_aligner_test.cpp)
  target_include_directories(roam_april_tag_aligner_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_april_tag_aligner_test ${catkin_LIBRARIES})
  add_dependencies(roam_april_tag_aligner_test roam_sim_nodelets roam_alignment_nodelets)
  # launch/april_tag_aligner.launch alone, fed bad and good images (rendered by roam_sim).
  add_rostest_gtest(roam_april_tag_aligner_inputs_test april_tag_aligner_inputs.test april_tag_aligner_inputs_test.cpp)
  target_include_directories(roam_april_tag_aligner_inputs_test PRIVATE ${catkin_INCLUDE_DIRS}
                             ${ROAM_REPOSITORY_DIR}/roam_alignment/test ${ROAM_REPOSITORY_DIR}/roam_sim/test)
  target_link_libraries(roam_april_tag_aligner_inputs_test roam_alignment roam_sim_camera ${catkin_LIBRARIES})
  add_dependencies(roam_april_tag_aligner_inputs_test roam_alignment_nodelets)
  # launch/sim_robot.launch + launch/explore.launch: one robot explores a small office.
  add_rostest_gtest(roam_explore_test explore.test explore_test.cpp)
  target_include_directories(roam_explore_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_explore_test ${catkin_LIBRARIES} roam_semantic_octomap_ros roam_sim_ros roam_sim_metrics)
  add_dependencies(roam_explore_test roam_sim_nodelets roam_semantic_octomap_nodelets roam_ssmi_planner_nodelets)
  # roam/PathFollower alone on launch/sim_robot.launch: ~pause.
  add_rostest_gtest(roam_path_follower_test path_follower.test path_follower_test.cpp)
  target_include_directories(roam_path_follower_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_path_follower_test ${catkin_LIBRARIES})
  add_dependencies(roam_path_follower_test roam_sim_nodelets roam_ssmi_planner_nodelets ${roam_EXPORTED_TARGETS})
  # roam/ViewpointOptimizer on a synthetic map and frontier paths sent by the test.
  add_rostest_gtest(roam_viewpoint_optimizer_test viewpoint_optimizer.test viewpoint_optimizer_test.cpp)
  target_include_directories(roam_viewpoint_optimizer_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_viewpoint_optimizer_test roam_ssmi_planner_ros roam_semantic_octomap_ros ${catkin_LIBRARIES})
  add_dependencies(roam_viewpoint_optimizer_test roam_ssmi_planner_nodelets)
  # launch/mapping.launch + launch/ground_truth_metrics.launch fed with
  # test/bags/office_square.bag (scripts/record_bag): metrics, CSV, bad maps.
  add_rostest_gtest(roam_ground_truth_metrics_test ground_truth_metrics.test ground_truth_metrics_test.cpp)
  target_include_directories(roam_ground_truth_metrics_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_ground_truth_metrics_test roam_sim_worlds roam_sim_metrics roam_semantic_octomap_ros
                        ${catkin_LIBRARIES})
  add_dependencies(roam_ground_truth_metrics_test roam_sim_nodelets roam_semantic_octomap_nodelets
                   ${roam_EXPORTED_TARGETS})
  # launch/explore.launch without a simulator: issue 11's bad-input matrix (/diagnostics
  # counters, nodes alive, nothing changed) for the mapping, planner, optimiser and follower.
  add_rostest_gtest(roam_bad_input_test bad_input.test bad_input_test.cpp)
  target_include_directories(roam_bad_input_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_bad_input_test ${catkin_LIBRARIES})
  add_dependencies(roam_bad_input_test roam_semantic_octomap_nodelets roam_ssmi_planner_nodelets ${roam_EXPORTED_TARGETS})
  # roam/Consensus alone: bad peer messages dropped with a warning, good ones integrated.
  add_rostest_gtest(roam_consensus_edge_test consensus_edge.test consensus_edge_test.cpp)
  target_include_directories(roam_consensus_edge_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_consensus_edge_test roam_consensus roam_semantic_octomap_ros ${catkin_LIBRARIES})
  add_dependencies(roam_consensus_edge_test roam_consensus_nodelets ${roam_EXPORTED_TARGETS})
  # launch/team_sim.launch (3 robots, roam/Consensus) beside one robot exploring alone:
  # issue 8's acceptance test (~3 min).
  add_rostest_gtest(roam_team_test team.test team_test.cpp)
  target_include_directories(roam_team_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_team_test ${catkin_LIBRARIES} roam_semantic_octomap_ros roam_sim_ros roam_sim_metrics)
  add_dependencies(roam_team_test roam_sim_nodelets roam_semantic_octomap_nodelets roam_ssmi_planner_nodelets
                   roam_consensus_nodelets)
  # scripts/team --multimaster --netns: three robots, each on its own master in its own
  # network namespace; a link cut for 30 s and a robot killed mid-run (issue 9).
  catkin_add_gtest(roam_team_multimaster_test team_multimaster_test.cpp)
  target_link_libraries(roam_team_multimaster_test GTest::gtest_main)
  target_compile_definitions(roam_team_multimaster_test PRIVATE ROAM_REPOSITORY_DIR="${ROAM_REPOSITORY_DIR}"
                             ROAM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(roam_team_multimaster_test roam_sim_nodelets roam_semantic_octomap_nodelets
                   roam_ssmi_planner_nodelets roam_consensus_nodelets roam_peer_sync_node ${roam_EXPORTED_TARGETS})
  # launch/robot.launch (platform jackal) with launch/sim_robot.launch as its drivers.
  add_rostest_gtest(roam_robot_launch_test robot_launch.test robot_launch_test.cpp)
  target_include_directories(roam_robot_launch_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_robot_launch_test roam_sim_camera ${catkin_LIBRARIES})
  add_dependencies(roam_robot_launch_test roam_sim_nodelets roam_semantic_octomap_nodelets roam_ssmi_planner_nodelets
                   roam_consensus_nodelets roam_alignment_nodelets roam_peer_sync_node ${roam_EXPORTED_TARGETS})
  # roam_peer_sync between rostest's master (robot1) and a roscore the test starts
  # (robot2), with the publisher below on robot2's master.
  add_executable(peer_sync_test_talker peer_sync_test_talker.cpp)
  target_include_directories(peer_sync_test_talker PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(peer_sync_test_talker ${catkin_LIBRARIES})
  add_rostest_gtest(roam_peer_sync_test peer_sync.test peer_sync_test.cpp)
  target_include_directories(roam_peer_sync_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(roam_peer_sync_test roam_peer_sync ${catkin_LIBRARIES})
  target_compile_definitions(roam_peer_sync_test PRIVATE ROAM_PEER_SYNC_EXECUTABLE="$<TARGET_FILE:roam_peer_sync_node>"
                             ROAM_PEER_SYNC_TALKER="$<TARGET_FILE:peer_sync_test_talker>")
  add_dependencies(roam_peer_sync_test roam_peer_sync_node peer_sync_test_talker)
endif()
