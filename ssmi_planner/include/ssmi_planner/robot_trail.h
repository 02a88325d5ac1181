#ifndef SSMI_PLANNER_ROBOT_TRAIL_H
#define SSMI_PLANNER_ROBOT_TRAIL_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"

namespace roam {

/// Where a ground robot drove: the ground under its footprint is free space, though a
/// camera that looks ahead never saw it. Without this, the unseen cells around the
/// robot would be unknown, so paths could not start there and frontiers would ring it.
class RobotTrail {
 public:
  /// footprint_radius [m] >= 0; throws std::invalid_argument.
  explicit RobotTrail(double footprint_radius);

  /// Records a position (points closer than a quarter footprint to the last are skipped).
  void add(const Eigen::Vector2d& position);
  /// `grid` with the unknown cells whose centres lie under the trail set free; cells the
  /// map observed are kept as they are.
  OccupancyGrid2D applyTo(const OccupancyGrid2D& grid) const;
  std::size_t size() const { return points_.size(); }

  /// `grid` with the cells holding `points` occupied (obstacles a bumper found).
  static OccupancyGrid2D withObstacles(const OccupancyGrid2D& grid, const std::vector<Eigen::Vector2d>& points);

 private:
  double radius_;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace roam

#endif
