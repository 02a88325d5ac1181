#ifndef SEMANTIC_OCTOMAP_GRID_PROJECTION_H
#define SEMANTIC_OCTOMAP_GRID_PROJECTION_H

#include <cstdint>
#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// Which voxels make the 2-D traversability grid of a ground robot.
struct GridProjectionOptions {
  double min_z = -0.5;  ///< z band [m] in the map frame
  double max_z = 1.2;  ///< a ground robot's height with its sensors; door lintels (2.1 m) stay out
  /// [m] the ground surface: voxels wholly below it make their cell known but never
  /// occupied (range noise puts floor returns under the floor, and some are mislabelled).
  double ground_z = 0.0;
  /// An occupied voxel blocks its cell only from this occupancy probability on: more
  /// evidence than one hit at prob_hit 0.7, so a single noisy or mislabelled return does
  /// not close a corridor or a doorway; a real obstacle is confirmed by the next frame.
  double obstacle_occupancy = 0.75;
  /// Occupied voxels of these classes (floor, road, grass) are driveable.
  std::vector<uint16_t> traversable_classes;
};

/// A 2-D grid as nav_msgs/OccupancyGrid holds it: row-major, rows along y, cell
/// (0, 0) at (origin_x, origin_y).
struct OccupancyGrid2D {
  static constexpr int8_t kUnknown = -1;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;

  double origin_x = 0.0, origin_y = 0.0, resolution = 0.0;
  int width = 0, height = 0;
  std::vector<int8_t> cells;

  int8_t at(int x, int y) const { return cells[static_cast<size_t>(y) * width + x]; }
  /// Cell holding a metric position, false when outside the grid.
  bool cellOf(double x, double y, int& cx, int& cy) const;
};

/// Projects the most likely map onto the ground plane: a cell is occupied when a
/// voxel above it within the z band and above the ground is occupied (at least
/// obstacle_occupancy) by a class that is not traversable, free when it is otherwise
/// known in that band, unknown when nothing there is known.
OccupancyGrid2D projectToGrid(const SemanticOcTree& tree, const GridProjectionOptions& options);

}  // namespace roam

#endif
