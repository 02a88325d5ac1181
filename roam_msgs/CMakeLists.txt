# Messages and services of the package "roam" (DESIGN.md §2: roam_msgs/ holds msg/
# and srv/, generated as package "roam"). Included by the top-level CMakeLists.txt
# before catkin_package(), which is where genmsg needs to run.

add_message_files(FILES
  FollowerStatus.msg
  GroundTruthMetrics.msg
  LedgerEntryMessage.msg
  LedgerMessage.msg
  MapStats.msg
  RobotPoseMessage.msg
  SemanticOctomap.msg
  TeamPlanMessage.msg
)
add_service_files(FILES
  BoundingBoxQuery.srv
  GetSemanticOctomap.srv
  LoadMap.srv
  SaveMap.srv
  WriteCsv.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

# generate_messages() leaves what catkin_package() must export (the msg-extras CMake
# file, the generated include directory, the generation targets) in variables of
# this directory's scope. catkin_package() runs in the parent, so hand them up.
foreach(_var CFG_EXTRAS INCLUDE_DIRS EXPORTED_TARGETS GENERATE_MESSAGES)
  set(${PROJECT_NAME}_${_var} ${${PROJECT_NAME}_${_var}} PARENT_SCOPE)
endforeach()
