#include "roam_consensus/team_plan.h"

#include <stdexcept>

#include "roam_consensus/se3_product.h"

namespace roam {

TeamPlan::TeamPlan(int robots, int horizon) : robots_(robots), horizon_(horizon) {
  if (robots < 1 || horizon < 1) throw std::invalid_argument("TeamPlan: robots and horizon must be positive");
  poses_.assign(static_cast<size_t>(robots) * horizon, Eigen::Isometry3d::Identity());
}

std::vector<Eigen::Isometry3d> TeamPlan::trajectory(int robot) const {
  const auto first = poses_.begin() + static_cast<long>(robot) * horizon_;
  return std::vector<Eigen::Isometry3d>(first, first + horizon_);
}

void TeamPlan::setTrajectory(int robot, const std::vector<Eigen::Isometry3d>& poses) {
  if (static_cast<int>(poses.size()) != horizon_ || robot < 0 || robot >= robots_)
    throw std::invalid_argument("TeamPlan::setTrajectory: a trajectory of the plan's horizon for one of its robots");
  for (int tau = 0; tau < horizon_; ++tau) pose(robot, tau) = poses[tau];
}

double planDistanceSquared(const TeamPlan& a, const TeamPlan& b, const se3::Vector6d& gamma) {
  if (!a.sameShape(b)) throw std::invalid_argument("planDistanceSquared: plans of different shapes");
  double sum = 0.0;
  for (size_t k = 0; k < a.poses().size(); ++k) sum += poseDistanceSquared(a.poses()[k], b.poses()[k], gamma);
  return sum;
}

}  // namespace roam
