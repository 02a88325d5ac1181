#include "semantic_octomap/grid_projection.h"

#include <octomap/octomap_utils.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {

bool OccupancyGrid2D::cellOf(double x, double y, int& cx, int& cy) const {
  cx = static_cast<int>(std::floor((x - origin_x) / resolution));
  cy = static_cast<int>(std::floor((y - origin_y) / resolution));
  return cx >= 0 && cy >= 0 && cx < width && cy < height;
}

OccupancyGrid2D projectToGrid(const SemanticOcTree& tree, const GridProjectionOptions& options) {
  if (!(options.obstacle_occupancy > 0.0 && options.obstacle_occupancy < 1.0))
    throw std::invalid_argument("projectToGrid: obstacle_occupancy must be in (0, 1)");
  OccupancyGrid2D grid;
  grid.resolution = tree.getResolution();
  if (tree.size() == 0) return grid;
  double min_x, min_y, min_z, max_x, max_y, max_z;
  tree.getMetricMin(min_x, min_y, min_z);
  tree.getMetricMax(max_x, max_y, max_z);
  grid.origin_x = min_x;
  grid.origin_y = min_y;
  grid.width = static_cast<int>(std::lround((max_x - min_x) / grid.resolution));
  grid.height = static_cast<int>(std::lround((max_y - min_y) / grid.resolution));
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, OccupancyGrid2D::kUnknown);
  const float obstacle_log_odds = octomap::logodds(options.obstacle_occupancy);

  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    if (it.getZ() + half <= options.min_z || it.getZ() - half >= options.max_z) continue;
    const bool obstacle =
        it.getZ() + half > options.ground_z && tree.isNodeOccupied(*it) &&
        it->getLogOdds() >= obstacle_log_odds &&
        std::find(options.traversable_classes.begin(), options.traversable_classes.end(),
                  it->semantics().mostLikelyClass()) == options.traversable_classes.end();
    // The leaf's footprint in cells (leaves align with the grid; pruned leaves span several).
    const int x0 = static_cast<int>(std::lround((it.getX() - half - grid.origin_x) / grid.resolution));
    const int y0 = static_cast<int>(std::lround((it.getY() - half - grid.origin_y) / grid.resolution));
    const int span = static_cast<int>(std::lround(it.getSize() / grid.resolution));
    for (int y = std::max(0, y0); y < std::min(grid.height, y0 + span); ++y)
      for (int x = std::max(0, x0); x < std::min(grid.width, x0 + span); ++x) {
        int8_t& cell = grid.cells[static_cast<size_t>(y) * grid.width + x];
        if (obstacle)
          cell = OccupancyGrid2D::kOccupied;
        else if (cell == OccupancyGrid2D::kUnknown)
          cell = OccupancyGrid2D::kFree;
      }
  }
  return grid;
}

}  // namespace roam
