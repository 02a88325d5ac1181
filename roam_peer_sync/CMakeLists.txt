# roam_peer_sync: the peers' topics on the local master across ROS masters (DESIGN.md
# §3 "Peer transport across masters"). The core speaks the ROS Master API over
# XmlRpc++ (shipped with roscpp) and needs no roscore to be tested; the node is a thin
# layer for parameters, logging and the status topic.
find_package(xmlrpcpp REQUIRED)

add_library(roam_peer_sync
  src/master_address.cpp
  src/team.cpp
  src/topic_filter.cpp
  src/master_answers.cpp
  src/timed_xmlrpc_call.cpp
  src/xmlrpc_master_client.cpp
  src/registration.cpp
  src/peer_link.cpp
  src/peer_mirror.cpp
)
target_include_directories(roam_peer_sync PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${xmlrpcpp_INCLUDE_DIRS})
target_link_libraries(roam_peer_sync PUBLIC ${xmlrpcpp_LIBRARIES})

add_executable(roam_peer_sync_node
  src/ros/peer_sync_node.cpp
  src/ros/peer_sync_params.cpp
  src/ros/peer_worker.cpp
  src/ros/peer_status_diagnostics.cpp
)
set_target_properties(roam_peer_sync_node PROPERTIES OUTPUT_NAME roam_peer_sync
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
target_include_directories(roam_peer_sync_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(roam_peer_sync_node roam_peer_sync roam_semantic_octomap_ros ${catkin_LIBRARIES})

install(TARGETS roam_peer_sync roam_peer_sync_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(roam_peer_sync_tests
    test_topic_filter
    test_team
    test_master_answers
    test_peer_mirror
    test_xmlrpc_master_client
  )
  foreach(t ${roam_peer_sync_tests})
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} roam_peer_sync GTest::gtest_main)
  endforeach()
endif()
