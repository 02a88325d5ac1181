#ifndef SSMI_PLANNER_PLANAR_SEMANTIC_MAP_H
#define SSMI_PLANNER_PLANAR_SEMANTIC_MAP_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/srle_ray.h"

namespace roam {

/// A ray in the plane, cast once from the centre of a cell: the offsets of the cells
/// it crosses (2-D DDA, Amanatides & Woo), its own cell first, up to `range_cells`.
struct PlanarRay {
  std::vector<Eigen::Vector2i> offsets;

  static PlanarRay cast(double angle, double range_cells);
};

/// Exp-2D's map (Sec. 5.5.2: the octree projected onto the ground plane, rays in that
/// plane): for every cell of the projected grid, the multi-class log-odds of one voxel
/// of its z band — the one most likely occupied among those that are not traversable
/// ground — so that a planar ray meets an obstacle where the projected map has one.
/// Columns where nothing but ground is known in the band, and space beyond the grid,
/// carry the prior h_0. Holds pointers into the tree: valid while the tree is unchanged.
class PlanarSemanticMap {
 public:
  PlanarSemanticMap(const SemanticOcTree& tree, const OccupancyGrid2D& grid, const GridProjectionOptions& band);

  int width() const { return width_; }
  int height() const { return height_; }
  const SemanticLogOdds& at(int x, int y) const { return *cells_[static_cast<size_t>(y) * width_ + x]; }

  /// The SRLE runs (Def. 3) of `ray` translated to cell (x, y): equal consecutive
  /// cells merged, stopped once p(free) of the cells so far drops below
  /// exp(log_free_limit) (as SrleRayCaster::setLogFreeLimit).
  SrleRay cast(int x, int y, const PlanarRay& ray, double log_free_limit) const;
  /// The same into `out`, reusing its storage.
  void cast(int x, int y, const PlanarRay& ray, double log_free_limit, SrleRay& out) const;

 private:
  int width_ = 0, height_ = 0;
  const SemanticLogOdds* prior_;
  double prior_log_free_;
  std::vector<const SemanticLogOdds*> cells_;
  std::vector<float> log_free_;  ///< log p(free) of each cell
};

}  // namespace roam

#endif
