#ifndef ROAM_CONSENSUS_TEAM_PLAN_H
#define ROAM_CONSENSUS_TEAM_PLAN_H

#include <Eigen/Geometry>

#include <vector>

#include "ssmi_planner/se3.h"

namespace roam {

/// A plan X of Sec. 6.5 for the whole team: T base poses for each of the |V| robots,
/// X_{l,tau} = pose(l, tau), stored robot by robot (the point of Se3Product).
class TeamPlan {
 public:
  TeamPlan() = default;
  /// Identity poses. Throws std::invalid_argument unless robots, horizon >= 1.
  TeamPlan(int robots, int horizon);

  int robots() const { return robots_; }
  int horizon() const { return horizon_; }
  Eigen::Isometry3d& pose(int robot, int tau) { return poses_[static_cast<size_t>(robot) * horizon_ + tau]; }
  const Eigen::Isometry3d& pose(int robot, int tau) const {
    return poses_[static_cast<size_t>(robot) * horizon_ + tau];
  }
  std::vector<Eigen::Isometry3d> trajectory(int robot) const;
  /// Throws std::invalid_argument unless `poses` has `horizon` poses.
  void setTrajectory(int robot, const std::vector<Eigen::Isometry3d>& poses);
  const std::vector<Eigen::Isometry3d>& poses() const { return poses_; }
  std::vector<Eigen::Isometry3d>& poses() { return poses_; }

  bool sameShape(const TeamPlan& other) const { return robots_ == other.robots_ && horizon_ == other.horizon_; }

 private:
  int robots_ = 0, horizon_ = 0;
  std::vector<Eigen::Isometry3d> poses_;
};

/// d^2(X^a, X^b) of (6.17): the Gamma-weighted pose distance of Sec. 6.5 summed over
/// every robot and time step. Plan disagreement between two robots is A_ij times it.
double planDistanceSquared(const TeamPlan& a, const TeamPlan& b, const se3::Vector6d& gamma);

}  // namespace roam

#endif
