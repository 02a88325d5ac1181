#ifndef SSMI_PLANNER_FREE_DISTANCE_H
#define SSMI_PLANNER_FREE_DISTANCE_H

#include <vector>

#include "semantic_octomap/grid_projection.h"

namespace roam {

/// What a distance is measured to.
enum class DistanceTo {
  /// Def. 5: the boundary of the maximum-likelihood free space (occupied or unknown).
  kNotFree,
  /// The nearest obstacle only (occupied cells): clearance, as in Table 5.1.
  kOccupied,
};

/// Distances [m] from the centres of the cells of a projected map: the free distance
/// d(v) of (5.9) at every viewpoint position, computed once per planning step
/// (Alg. 4 line 2) from a distance transform scaled by the resolution (Sec. 5.4).
/// Cells are measured centre to centre, so a free cell next to the boundary has
/// d = resolution and every cell outside the free space d = 0.
class FreeDistance {
 public:
  /// 2-D (Exp-2D): OpenCV's exact Euclidean transform (Felzenszwalb) of the grid.
  /// Space beyond the grid's edge is unknown, hence boundary.
  static FreeDistance planar(const OccupancyGrid2D& grid, DistanceTo to = DistanceTo::kNotFree);

  /// 3-D (Exp-3D): the exact Euclidean distance from the centre of the voxel holding
  /// (cell centre, z) to the nearest voxel centre outside the free space, over the
  /// voxels of the z band of `band` above the ground plane z = 0 (nothing below the
  /// plane the base stands on is in the way; occupied voxels of a traversable class
  /// are free). Per layer an exact 2-D transform, then the minimum over layers of
  /// dz^2 + d_layer^2, which is the exact 3-D transform restricted to one layer.
  static FreeDistance volumetric(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                 const GridProjectionOptions& band, double z);

  int width() const { return width_; }
  int height() const { return height_; }
  /// [m]; 0 outside the grid.
  double at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width_ && y < height_ ? distance_[static_cast<size_t>(y) * width_ + x] : 0.0;
  }

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> distance_;
};

}  // namespace roam

#endif
