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
TeamPlan frontierTeamPlan(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                          const std::vector<Eigen::Isometry3d>& team_poses, const SensorPattern& pattern,
                          const ExplorationOptions& options, int horizon);

}  // namespace roam

#endif
