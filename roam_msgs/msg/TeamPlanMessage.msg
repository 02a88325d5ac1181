# One robot's plan for the whole team after an iteration of Alg. 7 (Sec. 6.5): T base
# poses for each of the |V| robots, robot by robot in the team order of the team
# configuration (roam/Consensus, config/team_*.yaml). Published on roam/plan_out.

# Stamp of the iteration; frame_id is the shared world frame of the poses.
std_msgs/Header header
# The robot whose plan this is (the sender), e.g. "robot1".
string robot_id
# Planning round of the ledger (Alg. 8) this plan belongs to; rounds start at 1.
uint64 round
# Iterations of Alg. 7 done in this round (k), 0 for the initial plan (line 1).
uint32 iteration
# |V|, the number of robots of the team.
uint32 robots
# T, poses per robot.
uint32 horizon
# robots x horizon poses, 7 values each: x, y, z [m] in the world frame, then the unit
# quaternion qx, qy, qz, qw; robot l's pose tau is poses[7 (l * horizon + tau) ...
# 7 (l * horizon + tau) + 6]. float32, not geometry_msgs/Pose's float64: a plan goes out
# after every iteration, 20 a round, and float64 poses made plans a third of what a robot
# sent; float32 keeps a position to 4 um at 50 m.
float32[] poses
