# Progress of roam/PathFollower along its planned_path, published at its control rate.

uint8 IDLE = 0       # no path to follow; the robot stands
uint8 FOLLOWING = 1  # driving along the path
uint8 REACHED = 2    # the end of the path was reached; the robot stands
uint8 BLOCKED = 3    # an obstacle closed the path and no way around it exists; the robot stands

std_msgs/Header header
uint8 state
# Whether ~pause holds the base standing (state is still what it would follow).
bool paused
# header.stamp of the planned_path this status is about (tells plans apart).
time path_stamp
# Length of the path left, from the robot to its end [m].
float64 remaining_m
# Distance driven since the follower started [m].
float64 travelled_m
# Local re-plans around newly mapped obstacles on this path.
uint32 replans
# Where the base got stuck against an obstacle the map does not show (thin door leaves,
# unseen corners), or stood before one it could not pass, in header.frame_id, z = 0:
# planners treat these points as occupied.
geometry_msgs/Point[] contacts
