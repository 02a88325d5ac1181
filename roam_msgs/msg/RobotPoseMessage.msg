# A robot's base pose in the shared world frame, sent on roam/pose_out: the team's last
# known poses start every planning round (Alg. 7 line 1).

# Stamp of the pose; frame_id is the world frame.
std_msgs/Header header
# The robot whose pose this is, e.g. "robot1".
string robot_id
geometry_msgs/Pose pose
