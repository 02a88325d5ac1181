#ifndef ROAM_CONSENSUS_FRONTIER_TEAM_PLAN_H
#define ROAM_CONSENSUS_FRONTIER_TEAM_PLAN_H

#include <Eigen/Geometry>

#include <vector>

#include "roam_consensus/team_plan.h"
#include "ssmi_planner/exploration_planner.h"

namespace roam {

/// Alg. 7 line 1, X^i(0) = FRONTIER(p_t^i(m)) for every robot: on this robot's map and
/// its projection, each robot's best exploration path (Alg. 3 from that robot's last
/// known pose, `options.objective`) resampled to T poses (resamplePath, INITPATH); a
/// robot with no reachable frontier keeps T copies of its last known pose.
///
/// With `separation` > 0 (a departure from the printed line 1): robots are served in
/// team order, each taking its highest-scoring frontier whose centroid lies at least
/// `separation` metres from the frontiers taken before it (its best one when none
/// does). Taken as printed, robots that stand together all head for the same frontier
/// and the overlap penalty (6.16) only nudges their viewpoints apart; every robot
/// computes the same assignment from (nearly) the same team map.
TeamPlan frontierTeamPlan(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                          const std::vector<Eigen::Isometry3d>& team_poses, const SensorPattern& pattern,
                          const ExplorationOptions& options, int horizon, double separation = 0.0);

}  // namespace roam

#endif
