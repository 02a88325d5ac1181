#ifndef SSMI_PLANNER_FRONTIERS_H
#define SSMI_PLANNER_FRONTIERS_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"

namespace roam {

/// A connected boundary between explored free space and unexplored space (Sec. 4.3).
struct Frontier {
  std::vector<Eigen::Vector2i> cells;  ///< grid cells (x, y)
  Eigen::Vector2d centroid;            ///< [m] mean of the cell centres
  Eigen::Vector2i goal;                ///< the frontier cell nearest to the centroid
};

struct FrontierOptions {
  int min_cells = 5;  ///< smaller frontiers (noise, gaps between voxels) are ignored
};

/// Frontier cells are free cells with an unknown 8-neighbour (edge detection by
/// dilating the unknown mask, OpenCV); they are grouped into 8-connected components.
std::vector<Frontier> findFrontiers(const OccupancyGrid2D& grid, const FrontierOptions& options);

/// Whether a cell within `radius` [m] of `point` is unknown; beyond the grid's edge
/// counts as unknown (the grid spans only what the map knows).
bool unknownNear(const OccupancyGrid2D& grid, const Eigen::Vector2d& point, double radius);

/// Centre of a grid cell in metres.
Eigen::Vector2d cellCentre(const OccupancyGrid2D& grid, const Eigen::Vector2i& cell);

}  // namespace roam

#endif
