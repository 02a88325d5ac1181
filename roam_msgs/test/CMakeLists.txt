# Tests of the generated messages. Added by the top-level CMakeLists.txt after
# catkin_package() (catkin_add_gtest() needs the output directories it defines).

catkin_add_gtest(roam_msgs_serialization_test serialization_test.cpp)
target_include_directories(roam_msgs_serialization_test PRIVATE ${catkin_INCLUDE_DIRS})
# catkin links GTest::gtest only; the main() comes from gtest_main.
target_link_libraries(roam_msgs_serialization_test ${catkin_LIBRARIES} GTest::gtest_main)
add_dependencies(roam_msgs_serialization_test ${${PROJECT_NAME}_EXPORTED_TARGETS})

# The same message over a real TCPROS connection, under rostest (its own roscore).
find_package(rostest REQUIRED)
add_rostest_gtest(roam_msgs_transport_test transport.test transport_test.cpp)
target_include_directories(roam_msgs_transport_test PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_msgs_transport_test ${catkin_LIBRARIES})
add_dependencies(roam_msgs_transport_test ${${PROJECT_NAME}_EXPORTED_TARGETS})
