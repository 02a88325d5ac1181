# semantic_octomap: the ROS-free semantic OcTree core (Ch. 3).
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(BZip2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# Palette files for command-line tools (class_palette_file.h); nodelets read ROS parameters.
find_package(yaml-cpp REQUIRED)

add_library(roam_semantic_octomap
  src/class_palette.cpp
  src/sensor_model.cpp
  src/semantic_model.cpp
  src/semantic_log_odds.cpp
  src/node_record.cpp
  src/semantic_octree_node.cpp
  src/semantic_octree.cpp
  src/labelled_cloud_integrator.cpp
  src/map_codec.cpp
  src/map_statistics.cpp
  src/xyz_scan_file.cpp
  src/depth_projection.cpp
  src/grid_projection.cpp
  src/occupied_cells.cpp
  src/shared_semantic_map.cpp
  src/map_file.cpp
  src/class_palette_file.cpp
  src/top_down_class_image.cpp
  src/input_counters.cpp
  src/keyframe_gate.cpp
)
target_include_directories(roam_semantic_octomap PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(roam_semantic_octomap PUBLIC ${OCTOMAP_LIBRARIES} Eigen3::Eigen PRIVATE PkgConfig::ZSTD BZip2::BZip2 ${YAML_CPP_LIBRARIES})

# Analytic labelled-box scenes rendered by a pinhole camera (ROS-free), shared by the
# benchmark, the bag generator and the mapping rostest (#include "tools/synthetic_scene.h").
add_library(roam_synthetic_scene STATIC tools/synthetic_scene.cpp)
target_include_directories(roam_synthetic_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roam_synthetic_scene PUBLIC roam_semantic_octomap)

add_executable(bench_mapping tools/bench_mapping.cpp)
target_link_libraries(bench_mapping roam_semantic_octomap roam_synthetic_scene)
set_target_properties(bench_mapping PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS roam_semantic_octomap bench_mapping
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Tests that read ../shared find it through this definition.
  get_filename_component(ROAM_REPOSITORY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. REALPATH)
  get_filename_component(ROAM_SHARED_DIR ${ROAM_REPOSITORY_DIR}/../shared ABSOLUTE)
  catkin_add_gtest(test_semantic_log_odds test/test_semantic_log_odds.cpp)
  catkin_add_gtest(test_semantic_octree test/test_semantic_octree.cpp)
  catkin_add_gtest(test_labelled_cloud_integrator test/test_labelled_cloud_integrator.cpp)
  catkin_add_gtest(test_map_codec test/test_map_codec.cpp)
  catkin_add_gtest(test_real_scan_vs_octree test/test_real_scan_vs_octree.cpp)
  catkin_add_gtest(test_depth_projection test/test_depth_projection.cpp)
  catkin_add_gtest(test_map_views test/test_map_views.cpp)
  catkin_add_gtest(test_shared_semantic_map test/test_shared_semantic_map.cpp)
  catkin_add_gtest(test_map_file test/test_map_file.cpp)
  catkin_add_gtest(test_top_down_class_image test/test_top_down_class_image.cpp)
  catkin_add_gtest(test_input_counters test/test_input_counters.cpp)
  catkin_add_gtest(test_keyframe_gate test/test_keyframe_gate.cpp)
  foreach(t test_semantic_log_odds test_semantic_octree test_labelled_cloud_integrator test_map_codec
            test_real_scan_vs_octree test_depth_projection test_map_views test_shared_semantic_map test_map_file
            test_top_down_class_image test_input_counters test_keyframe_gate)
    target_link_libraries(${t} roam_semantic_octomap GTest::gtest_main)
    target_compile_definitions(${t} PRIVATE ROAM_SHARED_DIR="${ROAM_SHARED_DIR}"
                                            ROAM_CONFIG_DIR="${ROAM_REPOSITORY_DIR}/config")
  endforeach()
endif()

# ROS layer: message conversions and the nodelets roam/SemanticCloud, roam/SemanticMapping.
add_library(roam_semantic_octomap_ros
  src/ros/cloud_conversion.cpp
  src/ros/mapping_params.cpp
  src/ros/map_message.cpp
  src/ros/save_map_answer.cpp
  src/ros/heap_trimmer.cpp
  src/ros/semantic_map_source.cpp
  src/ros/param_checks.cpp
  src/ros/input_diagnostics.cpp
)
target_include_directories(roam_semantic_octomap_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_semantic_octomap_ros PUBLIC roam_semantic_octomap ${catkin_LIBRARIES})
add_dependencies(roam_semantic_octomap_ros ${roam_EXPORTED_TARGETS})
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_cloud_conversion test/test_cloud_conversion.cpp)
  target_link_libraries(test_cloud_conversion roam_semantic_octomap_ros GTest::gtest_main)
endif()

add_library(roam_semantic_octomap_nodelets
  src/ros/semantic_cloud_nodelet.cpp
  src/ros/semantic_mapping_nodelet.cpp
)
target_link_libraries(roam_semantic_octomap_nodelets roam_semantic_octomap_ros)
install(TARGETS roam_semantic_octomap_ros roam_semantic_octomap_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# The pipeline benchmark: roslaunch roam bench_mapping.launch
add_executable(bench_mapping_node tools/bench_mapping_node.cpp)
target_link_libraries(bench_mapping_node roam_semantic_octomap_ros roam_synthetic_scene)
add_dependencies(bench_mapping_node ${roam_EXPORTED_TARGETS})
set_target_properties(bench_mapping_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS bench_mapping_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
