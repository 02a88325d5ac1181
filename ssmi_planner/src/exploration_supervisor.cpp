#include "ssmi_planner/exploration_supervisor.h"

#include <cmath>
#include <stdexcept>

namespace roam {

ExplorationSupervisor::ExplorationSupervisor(const ExplorationSupervisorOptions& options)
    : options_(options), trail_(options.footprint_radius) {
  if (!(options_.look_around_spacing > 0.0)) throw std::invalid_argument("look_around_spacing must be positive");
  if (options_.look_around_steps < 1) throw std::invalid_argument("look_around_steps must be at least 1");
  if (!(options_.give_up_after >= 0.0)) throw std::invalid_argument("give_up_after must not be negative");
}

ExplorationDecision ExplorationSupervisor::decide(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                                  const PlanarPose& robot, const SensorPattern& pattern, double now_s) {
  trail_.add(robot.position());
  const OccupancyGrid2D known = trail_.applyTo(grid);
  ExplorationDecision decision;
  decision.plan = planExploration(tree, known, robot.position(), pattern, options_.exploration);
  const ExplorationPlan& plan = decision.plan;
  if (plan.best >= 0) {
    const std::vector<Eigen::Vector2d>& cells = plan.candidates[plan.best].path;
    decision.kind = ExplorationDecision::Kind::kFollowPath;
    for (size_t i = 0; i < cells.size(); ++i) {
      // Heading along the path; the last pose keeps the heading of the last step.
      const size_t from = i + 1 < cells.size() ? i : (i > 0 ? i - 1 : i);
      const Eigen::Vector2d d = cells[std::min(from + 1, cells.size() - 1)] - cells[from];
      decision.path.push_back({cells[i].x(), cells[i].y(), d.isZero() ? robot.yaw : std::atan2(d.y(), d.x())});
    }
    decision.path.front() = {robot.x, robot.y, decision.path.front().yaw};
    // The frontier cell the path serves (for an approach path, not its end): once it is
    // no longer a frontier, the path has done its job.
    goal_ = cellCentre(known, plan.candidates[plan.best].frontier.goal);
    last_look_around_.reset();
    nothing_since_.reset();
    return decision;
  }
  goal_.reset();
  if (!last_look_around_ || (*last_look_around_ - robot.position()).norm() >= options_.look_around_spacing) {
    decision.kind = ExplorationDecision::Kind::kLookAround;
    for (int k = 1; k <= options_.look_around_steps; ++k)
      decision.path.push_back({robot.x, robot.y, wrapAngle(robot.yaw + 2.0 * M_PI * k / options_.look_around_steps)});
    last_look_around_ = robot.position();
    return decision;
  }
  if (!nothing_since_) nothing_since_ = now_s;
  decision.kind = now_s - *nothing_since_ >= options_.give_up_after ? ExplorationDecision::Kind::kDone
                                                                    : ExplorationDecision::Kind::kWait;
  return decision;
}

bool ExplorationSupervisor::goalExplored(const OccupancyGrid2D& grid) const {
  if (!goal_) return false;
  int gx, gy;
  if (!grid.cellOf(goal_->x(), goal_->y(), gx, gy)) return false;
  // No unknown 8-neighbour left (1.5 cells reach the diagonal ones).
  return grid.at(gx, gy) != OccupancyGrid2D::kFree || !unknownNear(grid, *goal_, 1.5 * grid.resolution);
}

}  // namespace roam
