#include "ssmi_planner/exploration_planner.h"

#include <cmath>
#include <stdexcept>

namespace roam {

ExplorationObjective explorationObjectiveFromString(const std::string& name) {
  if (name == "ssmi") return ExplorationObjective::kSsmi;
  if (name == "fsmi") return ExplorationObjective::kFsmi;
  if (name == "frontier") return ExplorationObjective::kFrontier;
  throw std::invalid_argument("objective must be 'ssmi', 'fsmi' or 'frontier', got '" + name + "'");
}

std::vector<Eigen::Isometry3d> viewpointsAlong(const std::vector<Eigen::Vector2d>& path, double spacing,
                                               const Eigen::Isometry3d& base_T_sensor) {
  std::vector<Eigen::Isometry3d> poses;
  if (path.empty()) return poses;
  auto poseAt = [&](const Eigen::Vector2d& p, double yaw) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate(Eigen::Vector3d(p.x(), p.y(), 0.0));
    base.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return base * base_T_sensor;
  };
  double since_last = spacing;  // a viewpoint at the start
  double yaw = 0.0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i + 1 < path.size()) {
      const Eigen::Vector2d d = path[i + 1] - path[i];
      yaw = std::atan2(d.y(), d.x());
    }
    if (since_last >= spacing || i + 1 == path.size()) {
      poses.push_back(poseAt(path[i], yaw));
      since_last = 0.0;
    }
    if (i + 1 < path.size()) since_last += (path[i + 1] - path[i]).norm();
  }
  return poses;
}

ExplorationPlan planExploration(const SemanticOcTree& tree, const OccupancyGrid2D& grid, const Eigen::Vector2d& robot_xy,
                                const SensorPattern& pattern, const ExplorationOptions& options) {
  ExplorationPlan plan;
  if (!(options.min_goal_distance >= 0.0)) throw std::invalid_argument("min_goal_distance must not be negative");
  if (!(options.max_approach_distance >= 0.0))
    throw std::invalid_argument("max_approach_distance must not be negative");
  int sx, sy;
  if (!grid.cellOf(robot_xy.x(), robot_xy.y(), sx, sy)) return plan;
  const GridPathPlanner planner(grid, options.path);
  TrajectoryInformationOptions information_options;
  information_options.objective =
      options.objective == ExplorationObjective::kFsmi ? RayObjective::kFsmi : RayObjective::kSsmi;
  information_options.shared_near_range = options.shared_near_range;
  TrajectoryInformation information(tree, pattern, information_options);

  std::vector<uint8_t> reachable;  // from the robot, computed for the first unreachable frontier
  for (Frontier& frontier : findFrontiers(grid, options.frontiers)) {
    // The goal: the frontier cell nearest its centroid that the robot fits on. Frontier
    // cells against a wall are free but too close to it to stand on.
    const Eigen::Vector2i* goal = nullptr;
    for (const Eigen::Vector2i& cell : frontier.cells)
      if (planner.traversable(cell) &&
          (!goal || (cellCentre(grid, cell) - frontier.centroid).squaredNorm() <
                        (cellCentre(grid, *goal) - frontier.centroid).squaredNorm()))
        goal = &cell;
    std::vector<Eigen::Vector2i> cells;
    if (goal) {
      frontier.goal = *goal;
      cells = planner.plan(Eigen::Vector2i(sx, sy), frontier.goal);
    }
    bool approach = false;
    if (cells.empty() && options.max_approach_distance > 0.0) {
      if (reachable.empty()) reachable = planner.reachableFrom(Eigen::Vector2i(sx, sy));
      double nearest = options.max_approach_distance;
      Eigen::Vector2i best(-1, -1);
      for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x) {
          if (!reachable[static_cast<size_t>(y) * grid.width + x]) continue;
          const double d = (cellCentre(grid, {x, y}) - frontier.centroid).norm();
          if (d <= nearest) {
            nearest = d;
            best = {x, y};
          }
        }
      if (best.x() >= 0) {
        cells = planner.plan(Eigen::Vector2i(sx, sy), best);
        approach = true;
      }
    }
    if (cells.empty()) continue;
    if ((cellCentre(grid, cells.back()) - robot_xy).norm() < options.min_goal_distance) continue;
    ExplorationCandidate c;
    c.approach = approach;
    for (const Eigen::Vector2i& cell : cells) c.path.push_back(cellCentre(grid, cell));
    c.length = planner.length(cells);
    c.value = options.objective == ExplorationObjective::kFrontier
                  ? static_cast<double>(frontier.cells.size())
                  : information.evaluate(viewpointsAlong(c.path, options.pose_spacing, options.base_T_sensor));
    c.score = c.value / (c.length + options.terminal_cost);
    c.frontier = std::move(frontier);
    plan.candidates.push_back(std::move(c));
  }
  for (size_t i = 0; i < plan.candidates.size(); ++i)
    if (plan.best < 0 || plan.candidates[i].score > plan.candidates[plan.best].score) plan.best = static_cast<int>(i);
  return plan;
}

}  // namespace roam
