#ifndef SSMI_PLANNER_GRID_PATH_PLANNER_H
#define SSMI_PLANNER_GRID_PATH_PLANNER_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"

namespace roam {

struct GridPathOptions {
  double robot_radius = 0.5;  ///< [m] obstacles are inflated by it
  /// Paths keep away from obstacles where they can: a step into a cell closer than
  /// robot_radius + clearance_margin to an occupied cell costs up to (1 + clearance_weight)
  /// times its length, rising linearly as the clearance shrinks to robot_radius. A path
  /// that hugs the inflation boundary is blocked by the first noisy voxel next to it.
  double clearance_margin = 0.4;  ///< [m]
  double clearance_weight = 2.0;  ///< 0: shortest paths
  /// [m] where the only way on is narrower than robot_radius allows (range noise at
  /// 0.2 m voxels makes a doorway look ~0.4 m narrower than it is), paths may squeeze
  /// through cells farther than this from every occupied cell, at kSqueezeCostFactor
  /// times the cost: the base's own radius plus a margin. 0: off (robot_radius is hard).
  double squeeze_radius = 0.0;
};

/// 8-connected A* on the projected map (Alg. 3 PLANPATH): the robot drives through
/// free cells farther than its radius from every occupied cell (unknown cells are
/// never entered), or, with a squeeze_radius, through the narrower gaps it fits
/// through at a higher cost.
class GridPathPlanner {
 public:
  static constexpr double kEscapeCostFactor = 10.0;
  /// A squeeze is worth a detour of up to this many times its length.
  static constexpr double kSqueezeCostFactor = 10.0;

  GridPathPlanner(const OccupancyGrid2D& grid, const GridPathOptions& options);

  /// The cells from start to goal, or empty when the goal cannot be reached; the goal
  /// must be a free cell. A robot standing inside the inflation (it brushed a wall, or
  /// noise put a voxel next to it) may leave it: from a cell that is not traversable
  /// the path may step into free cells that are not traversable either, at
  /// kEscapeCostFactor times the cost, never closer to an occupied cell than the cell it
  /// steps from (clearance()), until it reaches a traversable or tight cell; it
  /// never enters the inflation from a traversable or tight cell. Tight cells cost
  /// kSqueezeCostFactor times their length.
  std::vector<Eigen::Vector2i> plan(const Eigen::Vector2i& start, const Eigen::Vector2i& goal) const;
  /// Per cell (row-major like the grid): whether plan() from `start` reaches it (by the
  /// same moves as plan()). Empty outside the grid.
  std::vector<uint8_t> reachableFrom(const Eigen::Vector2i& start) const;
  /// Free and farther than robot_radius from every occupied cell.
  bool traversable(const Eigen::Vector2i& cell) const;
  /// Free, not traversable, but farther than squeeze_radius from every occupied cell.
  bool tight(const Eigen::Vector2i& cell) const;
  /// Whether the robot standing at `cell` would touch an occupied cell (within its
  /// squeeze_radius of one, or robot_radius without squeezing); false outside the grid.
  bool nearObstacle(const Eigen::Vector2i& cell) const;
  /// [m] from the cell's centre to the nearest occupied cell's centre; 0 outside the grid.
  double clearance(const Eigen::Vector2i& cell) const;
  /// The grid it plans on.
  const OccupancyGrid2D& grid() const { return grid_; }
  /// Path length [m] along cell centres (the geometric length, without clearance costs).
  double length(const std::vector<Eigen::Vector2i>& path) const;

 private:
  const OccupancyGrid2D& grid_;
  std::vector<uint8_t> clear_;   ///< per cell: free with enough clearance
  std::vector<uint8_t> tight_;   ///< per cell: free, enterable only by squeezing
  std::vector<uint8_t> near_;    ///< per cell: within the hard radius of an occupied cell
  std::vector<float> penalty_;   ///< per cell: the clearance cost factor - 1 (GridPathOptions)
  std::vector<float> distance_;  ///< per cell: to the nearest occupied cell's centre, in cells

  float distanceInCells(const Eigen::Vector2i& cell) const;  ///< distance_ of a cell inside the grid
  /// Whether a path may step from `from` to its neighbour `to` (see plan()).
  bool mayStep(const Eigen::Vector2i& from, const Eigen::Vector2i& to) const;
};

}  // namespace roam

#endif
