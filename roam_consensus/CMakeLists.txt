# roam_consensus: distributed Riemannian optimisation (Alg. 5), map consensus on octree
# leaves (Alg. 6), team planning on SE(3) (Alg. 7) and the planning ledger (Alg. 8) of
# Ch. 6, a ROS-free library on semantic_octomap and ssmi_planner's viewpoint objective.
add_library(roam_consensus
  src/sphere.cpp
  src/se3_product.cpp
  src/communication_graph.cpp
  src/log_odds_expansion.cpp
  src/map_consensus.cpp
  src/map_discrepancy.cpp
  src/map_objective.cpp
  src/map_rounds.cpp
  src/map_sender.cpp
  src/neighbour_map_buffer.cpp
  src/team_mean_map.cpp
  src/team_plan.cpp
  src/fov_overlap.cpp
  src/team_plan_consensus.cpp
  src/viewpoint_gradient.cpp
  src/frontier_team_plan.cpp
  src/ledger.cpp
  src/planning_mode.cpp
  src/message_gate.cpp
  src/row_progress.cpp
)
target_include_directories(roam_consensus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roam_consensus PUBLIC roam_viewpoint_optimizer)
install(TARGETS roam_consensus
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(roam_consensus_tests
    test_distributed_optimizer
    test_map_consensus
    test_map_exchange
    test_team_plan
    test_ledger
    test_network_edge
    test_row_progress
  )
  foreach(t ${roam_consensus_tests})
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} roam_consensus GTest::gtest_main)
  endforeach()
  # The small maps of the viewpoint optimiser's tests.
  target_include_directories(test_team_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ssmi_planner/test)
endif()

# What consensus costs a robot on a 50 x 50 m map: rosrun roam bench_consensus
add_executable(bench_consensus tools/bench_consensus.cpp)
target_link_libraries(bench_consensus roam_consensus)
set_target_properties(bench_consensus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS bench_consensus RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- ROS: parameters and message conversions, and the nodelet roam/Consensus
# (nodelet_plugins.xml; launch/team_sim.launch) ---
add_library(roam_consensus_ros
  src/ros/consensus_params.cpp
  src/ros/consensus_messages.cpp
)
target_include_directories(roam_consensus_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_consensus_ros PUBLIC roam_consensus roam_semantic_octomap_ros ${catkin_LIBRARIES})
add_dependencies(roam_consensus_ros ${roam_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_consensus_messages test/test_consensus_messages.cpp)
  target_link_libraries(test_consensus_messages roam_consensus_ros GTest::gtest_main)
endif()

add_library(roam_consensus_nodelets src/ros/consensus_nodelet.cpp)
target_link_libraries(roam_consensus_nodelets roam_consensus_ros roam_ssmi_planner_ros)
install(TARGETS roam_consensus_ros roam_consensus_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
