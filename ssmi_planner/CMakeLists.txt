# ssmi_planner: semantic Shannon mutual information over SRLE rays (Ch. 4), a
# ROS-free library on top of semantic_octomap. Frontiers, A*, the SE(3) viewpoint
# optimiser and the planner nodelets join it as they are written.
add_library(roam_ssmi_planner
  src/srle_ray.cpp
  src/semantic_information.cpp
  src/sensor_pattern.cpp
  src/trajectory_information.cpp
  src/frontiers.cpp
  src/grid_path_planner.cpp
  src/exploration_planner.cpp
  src/exploration_supervisor.cpp
  src/pure_pursuit.cpp
  src/robot_trail.cpp
  src/motion_check.cpp
  src/path_blockage.cpp
  src/recent_obstacles.cpp
  src/progress_watchdog.cpp
  src/follower_contacts.cpp
)
target_include_directories(roam_ssmi_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_link_libraries(roam_ssmi_planner PUBLIC roam_semantic_octomap Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(roam_ssmi_planner PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS roam_ssmi_planner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_semantic_information test/test_semantic_information.cpp)
  catkin_add_gtest(test_trajectory_information test/test_trajectory_information.cpp)
  catkin_add_gtest(test_exploration test/test_exploration.cpp)
  catkin_add_gtest(test_exploration_supervisor test/test_exploration_supervisor.cpp)
  catkin_add_gtest(test_pure_pursuit test/test_pure_pursuit.cpp)
  catkin_add_gtest(test_motion_check test/test_motion_check.cpp)
  catkin_add_gtest(test_path_blockage test/test_path_blockage.cpp)
  catkin_add_gtest(test_recent_obstacles test/test_recent_obstacles.cpp)
  catkin_add_gtest(test_progress_watchdog test/test_progress_watchdog.cpp)
  catkin_add_gtest(test_follower_contacts test/test_follower_contacts.cpp)
  foreach(t test_semantic_information test_trajectory_information test_exploration test_exploration_supervisor
            test_pure_pursuit test_motion_check test_path_blockage test_recent_obstacles test_progress_watchdog
            test_follower_contacts)
    target_link_libraries(${t} roam_ssmi_planner GTest::gtest_main)
  endforeach()
endif()

# What SRLE saves on a simulated street map: rosrun roam bench_information
add_executable(bench_information tools/bench_information.cpp)
target_link_libraries(bench_information roam_ssmi_planner roam_synthetic_scene)
set_target_properties(bench_information PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS bench_information RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The SE(3) viewpoint optimiser of Ch. 5 (ROS-free): Lie-group algebra (Sec. 2.4),
# the viewpoint grid with cached information, free distance, weights (5.13)-(5.14),
# the objective (5.12) with its gradient (5.15), and Alg. 4.
add_library(roam_viewpoint_optimizer
  src/se3.cpp
  src/free_distance.cpp
  src/planar_semantic_map.cpp
  src/viewpoint_grid.cpp
  src/viewpoint_information.cpp
  src/viewpoint_weights.cpp
  src/viewpoint_objective.cpp
  src/initial_trajectory.cpp
  src/viewpoint_optimizer.cpp
  src/viewpoint_path.cpp
)
target_link_libraries(roam_viewpoint_optimizer PUBLIC roam_ssmi_planner PRIVATE ${OpenCV_LIBS})
target_include_directories(roam_viewpoint_optimizer PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS roam_viewpoint_optimizer
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_se3 test/test_se3.cpp)
  catkin_add_gtest(test_viewpoint_information test/test_viewpoint_information.cpp)
  catkin_add_gtest(test_viewpoint_optimizer test/test_viewpoint_optimizer.cpp)
  catkin_add_gtest(test_viewpoint_path test/test_viewpoint_path.cpp)
  foreach(t test_se3 test_viewpoint_information test_viewpoint_optimizer test_viewpoint_path)
    target_link_libraries(${t} roam_viewpoint_optimizer GTest::gtest_main)
  endforeach()
endif()

# The street drive both planner benchmarks map (tools/street_drive.h).
add_library(roam_street_drive STATIC tools/street_drive.cpp)
target_link_libraries(roam_street_drive PUBLIC roam_synthetic_scene Eigen3::Eigen)
target_link_libraries(bench_information roam_street_drive)

# Alg. 4 on the street drive: rosrun roam bench_viewpoints
add_executable(bench_viewpoints tools/bench_viewpoints.cpp)
target_link_libraries(bench_viewpoints roam_viewpoint_optimizer roam_street_drive)
set_target_properties(bench_viewpoints PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS bench_viewpoints RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- ROS: parameter readers and message conversions, the nodelets roam/SsmiPlanner,
# roam/ViewpointOptimizer and roam/PathFollower (nodelet_plugins.xml; launch/explore.launch) ---
add_library(roam_ssmi_planner_ros
  src/ros/planner_params.cpp
  src/ros/planner_conversions.cpp
  src/ros/viewpoint_messages.cpp
)
target_include_directories(roam_ssmi_planner_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_ssmi_planner_ros PUBLIC roam_viewpoint_optimizer roam_semantic_octomap_ros ${catkin_LIBRARIES})
add_dependencies(roam_ssmi_planner_ros ${roam_EXPORTED_TARGETS})

add_library(roam_ssmi_planner_nodelets
  src/ros/ssmi_planner_nodelet.cpp
  src/ros/viewpoint_optimizer_nodelet.cpp
  src/ros/path_follower_nodelet.cpp
)
target_link_libraries(roam_ssmi_planner_nodelets roam_ssmi_planner_ros roam_semantic_octomap_ros)
install(TARGETS roam_ssmi_planner_ros roam_ssmi_planner_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_planner_conversions test/test_planner_conversions.cpp)
  catkin_add_gtest(test_viewpoint_messages test/test_viewpoint_messages.cpp)
  foreach(t test_planner_conversions test_viewpoint_messages)
    target_link_libraries(${t} roam_ssmi_planner_ros GTest::gtest_main)
  endforeach()
endif()
