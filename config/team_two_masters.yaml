# roam_peer_sync's team: every robot (its id is its namespace) and its own ROS master.
# These are two masters on one machine (README, roam_peer_sync: two robots by hand);
# on real robots each master_uri names that robot's address, e.g. http://husky1:11311.
team:
  - {id: robot1, master_uri: "http://localhost:13311"}
  - {id: robot2, master_uri: "http://localhost:13312"}
