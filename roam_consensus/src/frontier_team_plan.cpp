#include "roam_consensus/frontier_team_plan.h"

#include "ssmi_planner/initial_trajectory.h"

namespace roam {

namespace {

/// The candidate robot l takes: the best-scoring one whose frontier centroid is at
/// least `separation` from every taken one, else the plan's best.
int chooseCandidate(const ExplorationPlan& plan, const std::vector<Eigen::Vector2d>& taken, double separation) {
  int choice = -1;
  for (int c = 0; c < static_cast<int>(plan.candidates.size()); ++c) {
    const ExplorationCandidate& candidate = plan.candidates[c];
    bool apart = true;
    for (const Eigen::Vector2d& t : taken) apart = apart && (candidate.frontier.centroid - t).norm() >= separation;
    if (apart && (choice < 0 || candidate.score > plan.candidates[choice].score)) choice = c;
  }
  return choice >= 0 ? choice : plan.best;
}

}  // namespace

TeamPlan frontierTeamPlan(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                          const std::vector<Eigen::Isometry3d>& team_poses, const SensorPattern& pattern,
                          const ExplorationOptions& options, int horizon, double separation) {
  TeamPlan plan(static_cast<int>(team_poses.size()), horizon);
  std::vector<Eigen::Vector2d> taken;
  for (int l = 0; l < plan.robots(); ++l) {
    const Eigen::Vector2d xy = team_poses[l].translation().head<2>();
    const ExplorationPlan exploration = planExploration(tree, grid, xy, pattern, options);
    const int choice = separation > 0.0 ? chooseCandidate(exploration, taken, separation) : exploration.best;
    if (choice >= 0) {
      const ExplorationCandidate& candidate = exploration.candidates[choice];
      taken.push_back(candidate.frontier.centroid);
      plan.setTrajectory(l, resamplePath(candidate.path, horizon));
    } else {
      plan.setTrajectory(l, std::vector<Eigen::Isometry3d>(horizon, team_poses[l]));
    }
  }
  return plan;
}

}  // namespace roam
