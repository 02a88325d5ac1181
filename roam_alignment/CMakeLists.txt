# roam_alignment: the world-frame alignment of Sec. 6.6.3. A ROS-free core (AprilTag
# detection with libapriltag, camera-tag pose, the averaging filter, world -> odom) and
# the nodelet roam/AprilTagAligner around it (nodelet_plugins.xml).

# Debian's libapriltag-dev ships a pkg-config file but no CMake config.
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_library(roam_alignment
  src/grey_image.cpp
  src/tag_detector.cpp
  src/pose_average.cpp
  src/world_alignment.cpp
  src/tag_aligner.cpp
)
target_include_directories(roam_alignment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roam_alignment PUBLIC Eigen3::Eigen PRIVATE PkgConfig::APRILTAG)

if(CATKIN_ENABLE_TESTING)
  # Detection and pose are checked on images rendered by roam_sim's camera
  # (roam_sim/test/box_room_world.h: an analytic room) against the poses they were
  # rendered from.
  foreach(t test_tag_detector test_pose_average test_tag_aligner)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test ${CMAKE_CURRENT_SOURCE_DIR}/../roam_sim/test)
    target_link_libraries(${t} roam_alignment roam_sim_camera GTest::gtest_main)
  endforeach()
endif()

# ROS layer: parameters and message conversions (roam_alignment_ros) and the nodelet.
add_library(roam_alignment_ros
  src/ros/aligner_params.cpp
  src/ros/camera_conversion.cpp
)
target_include_directories(roam_alignment_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_alignment_ros PUBLIC roam_alignment roam_semantic_octomap_ros ${catkin_LIBRARIES})

add_library(roam_alignment_nodelets src/ros/april_tag_aligner_nodelet.cpp)
target_link_libraries(roam_alignment_nodelets roam_alignment_ros)
add_dependencies(roam_alignment_nodelets ${roam_EXPORTED_TARGETS})

install(TARGETS roam_alignment roam_alignment_ros roam_alignment_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
