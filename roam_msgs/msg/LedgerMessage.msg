# A robot's view of the planning ledger (Alg. 8), sent every t_p^pub on roam/ledger_out.

# Stamp of the publication (a heartbeat: the sender's own sequence grows with each).
std_msgs/Header header
# The sender, e.g. "robot1".
string robot_id
# One entry per robot of the team, in the team order of the team configuration.
LedgerEntryMessage[] entries
# Robots whose map messages the sender cannot follow any more (a delta came without the
# version before it, e.g. after a lost message): each of them sends its next map full.
string[] full_map_from
# The last map round whose team mean (every robot's map of that round) the sender holds,
# 0 for none: a neighbour sends its next map as a delta against that mean (is_predicted
# of roam/SemanticOctomap) only when every robot said it holds it.
uint64 team_mean_round
