#include "roam_consensus/frontier_team_plan.h"

#include "ssmi_planner/initial_trajectory.h"

namespace roam {

TeamPlan frontierTeamPlan(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                          const std::vector<Eigen::Isometry3d>& team_poses, const SensorPattern& pattern,
                          const ExplorationOptions& options, int horizon) {
  TeamPlan plan(static_cast<int>(team_poses.size()), horizon);
  for (int l = 0; l < plan.robots(); ++l) {
    const Eigen::Vector2d xy = team_poses[l].translation().head<2>();
    const ExplorationPlan exploration = planExploration(tree, grid, xy, pattern, options);
    if (exploration.best >= 0)
      plan.setTrajectory(l, resamplePath(exploration.candidates[exploration.best].path, horizon));
    else
      plan.setTrajectory(l, std::vector<Eigen::Isometry3d>(horizon, team_poses[l]));
  }
  return plan;
}

}  // namespace roam
