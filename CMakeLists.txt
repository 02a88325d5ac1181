cmake_minimum_required(VERSION 3.10)
project(roam)

# One catkin package "roam"; each component is a subdirectory (DESIGN.md §2).

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  geometry_msgs
  message_filters
  message_generation
  nav_msgs
  nodelet
  rosbag
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2_eigen
  tf2_msgs
  tf2_ros
  visualization_msgs
)

# Messages and services (generated as package "roam"); must precede catkin_package().
add_subdirectory(roam_msgs)
# Generated headers (<roam/SemanticOctomap.h>, ...) for every component below;
# targets using them add_dependencies(<target> ${roam_EXPORTED_TARGETS}).
include_directories(BEFORE ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})

catkin_package(
  CATKIN_DEPENDS diagnostic_msgs geometry_msgs message_filters message_runtime nav_msgs nodelet roscpp sensor_msgs std_msgs
                 std_srvs tf2_eigen tf2_ros visualization_msgs
)

if(CATKIN_ENABLE_TESTING)
  # catkin skips a GTest with only a warning when GTest is missing; a test that was
  # never built must not look like a test that passed.
  if(NOT TARGET GTest::gtest)
    message(FATAL_ERROR "GTest not found: install libgtest-dev (scripts/setup does).")
  endif()
  add_subdirectory(roam_msgs/test)
endif()

add_subdirectory(semantic_octomap)
add_subdirectory(ssmi_planner)
add_subdirectory(roam_consensus)
add_subdirectory(roam_alignment)
add_subdirectory(roam_peer_sync)
add_subdirectory(roam_sim)
add_subdirectory(roam_experiments)

# Integration tests (rostest, recorded bags) and the bag generator.
add_subdirectory(test)

if(CATKIN_ENABLE_TESTING)
  # The test programs (every target catkin hangs under `tests`) compile at -O1: the code
  # they exercise is in the libraries, built with the build type's flags, and at -O3 the
  # test sources, each pulling in roscpp and GTest, took a quarter longer to compile
  # (21 s against 16 s for mapping_test.cpp) in a CI run that has 20 minutes.
  get_property(roam_test_targets TARGET tests PROPERTY MANUALLY_ADDED_DEPENDENCIES)
  foreach(t IN LISTS roam_test_targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_compile_options(${t} PRIVATE -O1)
    endif()
  endforeach()
endif()
