#ifndef SSMI_PLANNER_GRID_PATH_PLANNER_H
#define SSMI_PLANNER_GRID_PATH_PLANNER_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"

namespace roam {

struct GridPathOptions {
  double robot_radius = 0.5;  ///< [m] obstacles are inflated by it
};

/// 8-connected A* on the projected map (Alg. 3 PLANPATH): the robot drives through
/// free cells farther than its radius from every occupied cell (unknown cells are
/// never entered).
class GridPathPlanner {
 public:
  GridPathPlanner(const OccupancyGrid2D& grid, const GridPathOptions& options);

  /// The cells from start to goal, or empty when the goal cannot be reached. The
  /// start cell is accepted even inside the inflation (a robot that brushed a wall
  /// must still be able to leave); the goal must be a free cell.
  std::vector<Eigen::Vector2i> plan(const Eigen::Vector2i& start, const Eigen::Vector2i& goal) const;
  bool traversable(const Eigen::Vector2i& cell) const;
  /// Path length [m] along cell centres.
  double length(const std::vector<Eigen::Vector2i>& path) const;

 private:
  const OccupancyGrid2D& grid_;
  std::vector<uint8_t> clear_;  ///< per cell: free with enough clearance
};

}  // namespace roam

#endif
