# roam_experiments: the dissertation's single-robot experiments run in-process (issue 10,
# scripts/experiments): a closed exploration loop over roam_sim's worlds and camera, the
# mapping library and the planners of ssmi_planner, stepped in distance, not real time.
# Like the tests, it is the one place besides launch files that uses roam_sim (DESIGN §2).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_library(roam_experiments
  src/simulated_sensor.cpp
  src/world_clearance.cpp
  src/exploration_loop.cpp
  src/experiment_options.cpp
)
target_include_directories(roam_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(roam_experiments
  PUBLIC roam_viewpoint_optimizer roam_sim_camera roam_sim_metrics roam_sim_worlds
  PRIVATE ${OpenCV_LIBS})

# The runs of scripts/experiments ssmi2d | gradient2d | precision3d: rosrun roam run_exploration --help
add_executable(run_exploration tools/run_exploration.cpp)
target_link_libraries(run_exploration roam_experiments)
set_target_properties(run_exploration PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS roam_experiments run_exploration
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_world_clearance test/test_world_clearance.cpp)
  catkin_add_gtest(test_exploration_loop test/test_exploration_loop.cpp)
  catkin_add_gtest(test_obstacle_layer_office test/test_obstacle_layer_office.cpp)
  foreach(t test_world_clearance test_exploration_loop test_obstacle_layer_office)
    target_link_libraries(${t} roam_experiments GTest::gtest_main)
  endforeach()
endif()
