# The team of test/robot_launch.test: robot1 is the robot under test (its own entry is
# only checked for form); robot2's master is on port 9 (discard), where nothing answers,
# so roam_peer_sync keeps polling it and never reaches another session's masters.
team:
  - {id: robot1, master_uri: "http://localhost:11311"}
  - {id: robot2, master_uri: "http://localhost:9"}
