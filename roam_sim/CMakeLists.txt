# roam_sim: simulated worlds, robots, an RGB-D-semantic camera and ground-truth metrics
# of maps (ROS-free core), the nodelets roam/SimRobot (launch/sim_robot.launch) and
# roam/GroundTruthMetrics (launch/ground_truth_metrics.launch), and the scripted driver
# drive_script (scripts/record_bag).

# --- worlds: labelled voxel worlds, procedural village / office, .bt/.ot loading ---
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(Threads REQUIRED)

add_library(roam_sim_worlds
  src/voxel_world.cpp
  src/voxel_shapes.cpp
  src/village_world.cpp
  src/office_world.cpp
  src/height_class_rules.cpp
  src/octomap_world.cpp
  src/world_loader.cpp
)
target_include_directories(roam_sim_worlds PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(roam_sim_worlds PUBLIC Eigen3::Eigen PRIVATE ${OCTOMAP_LIBRARIES})

# Rays and camera frames per second in the village: rosrun roam bench_world_raycast [seed] [size_m]
add_executable(bench_world_raycast tools/bench_world_raycast.cpp)
target_link_libraries(bench_world_raycast roam_sim_worlds roam_sim_camera)
set_target_properties(bench_world_raycast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS roam_sim_worlds bench_world_raycast
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Tests read ../shared (the building scan) and config/ (the class palettes).
  get_filename_component(ROAM_REPOSITORY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. REALPATH)
  get_filename_component(ROAM_SHARED_DIR ${ROAM_REPOSITORY_DIR}/../shared ABSOLUTE)
  set(roam_sim_world_tests test_voxel_world test_procedural_worlds test_sim_classes test_octomap_world
                           test_world_loader)
  foreach(t ${roam_sim_world_tests})
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} roam_sim_worlds ${OCTOMAP_LIBRARIES} Threads::Threads GTest::gtest_main)
    target_compile_definitions(${t} PRIVATE ROAM_SHARED_DIR="${ROAM_SHARED_DIR}"
                                            ROAM_CONFIG_DIR="${ROAM_REPOSITORY_DIR}/config")
  endforeach()
endif()

# --- camera: depth / label / RGB rendering with noise and an AprilTag ---
# Debian's libapriltag-dev ships a pkg-config file but no CMake config.
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_library(roam_sim_camera
  src/camera_model.cpp
  src/april_tag.cpp
  src/rgbd_camera.cpp
)
target_include_directories(roam_sim_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roam_sim_camera PUBLIC Eigen3::Eigen PRIVATE PkgConfig::APRILTAG)

install(TARGETS roam_sim_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The tests render test/box_room_world.h, an analytic World, and check the tags with
  # libapriltag's own renderer, detector and pose estimate.
  set(roam_sim_camera_tests test_camera_model test_april_tag test_rgbd_camera test_tag_detection)
  foreach(t ${roam_sim_camera_tests})
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} roam_sim_camera PkgConfig::APRILTAG GTest::gtest_main)
  endforeach()
endif()

# --- robot: differential-drive kinematics, scripted paths ---
add_library(roam_sim_robot src/diff_drive.cpp src/drive_script.cpp)
target_include_directories(roam_sim_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roam_sim_robot PUBLIC Eigen3::Eigen)
install(TARGETS roam_sim_robot
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  foreach(t test_diff_drive test_drive_script)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} roam_sim_robot GTest::gtest_main)
  endforeach()
endif()

# --- ground truth: coverage, per-class precision / recall, entropy of a robot's map ---
# (and the world seen from above as a map is, world_top_down.h)
add_library(roam_sim_metrics src/ground_truth_metrics.cpp src/metrics_csv.cpp src/recent_metrics_records.cpp
            src/reused_map_tree.cpp src/world_top_down.cpp)
target_include_directories(roam_sim_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roam_sim_metrics PUBLIC roam_semantic_octomap roam_sim_worlds Eigen3::Eigen)

# A saved map or a simulated world seen from above, as a PNG (the demo report):
# rosrun roam render_topdown --map FILE.ot|--world office ... --classes PALETTE.yaml --out FILE.png
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(render_topdown tools/render_topdown.cpp)
target_include_directories(render_topdown PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(render_topdown roam_sim_metrics roam_sim_worlds ${OpenCV_LIBS})
set_target_properties(render_topdown PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS roam_sim_metrics render_topdown
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_ground_truth_metrics test/test_ground_truth_metrics.cpp)
  target_include_directories(test_ground_truth_metrics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_ground_truth_metrics roam_sim_metrics GTest::gtest_main)
  catkin_add_gtest(test_metrics_csv test/test_metrics_csv.cpp)
  target_link_libraries(test_metrics_csv roam_sim_metrics GTest::gtest_main)
  catkin_add_gtest(test_reused_map_tree test/test_reused_map_tree.cpp)
  target_link_libraries(test_reused_map_tree roam_sim_metrics GTest::gtest_main)
  catkin_add_gtest(test_world_top_down test/test_world_top_down.cpp)
  target_link_libraries(test_world_top_down roam_sim_metrics roam_sim_worlds GTest::gtest_main)
endif()

# --- ROS: the nodelets and the scripted driver ---
# roam/SimRobot: world + differential drive + RGB-D-semantic camera of one robot;
# roam/GroundTruthMetrics: the robots' maps scored against the same world
# (nodelet_plugins.xml). Both read the world from the same parameters
# (src/ros/world_params.cpp) and the class palette with semantic_octomap's paletteFromParam.
add_library(roam_sim_ros src/ros/world_params.cpp)
target_include_directories(roam_sim_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_sim_ros PUBLIC roam_sim_worlds roam_semantic_octomap_ros ${catkin_LIBRARIES})
add_library(roam_sim_nodelets
  src/ros/sim_robot_nodelet.cpp
  src/ros/ground_truth_metrics_nodelet.cpp
)
target_include_directories(roam_sim_nodelets PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_sim_nodelets roam_sim_ros roam_sim_camera roam_sim_robot roam_sim_metrics
                      roam_semantic_octomap_ros roam_alignment ${catkin_LIBRARIES})
add_dependencies(roam_sim_nodelets ${roam_EXPORTED_TARGETS})

# cmd_vel from a drive script: rosrun roam drive_script square cmd_vel:=/robot1/cmd_vel
add_executable(drive_script tools/drive_script.cpp)
target_include_directories(drive_script PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(drive_script roam_sim_robot ${catkin_LIBRARIES})
set_target_properties(drive_script PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS roam_sim_ros roam_sim_nodelets drive_script
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
