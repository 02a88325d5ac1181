#ifndef SSMI_PLANNER_SRLE_RAY_H
#define SSMI_PLANNER_SRLE_RAY_H

#include <octomap/octomap_types.h>

#include <limits>
#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// One run of a semantic run-length encoded ray (Def. 3): `width` consecutive octree
/// elements (finest voxels) along the ray that share the multi-class log-odds.
struct SrleRun {
  int width;
  /// h_t of the run: the tree's node (or its prior h_0 in unknown space), so a ray is
  /// valid while the tree is unchanged; hand-made rays point to their own storage.
  const SemanticLogOdds* log_odds;
};

/// A ray cast through a semantic octree as SRLE runs, up to its maximum range.
struct SrleRay {
  std::vector<SrleRun> runs;
  int elements = 0;  ///< N: finest voxels along the ray (the sum of the widths)

  int numRuns() const { return static_cast<int>(runs.size()); }  ///< Q
};

/// Casts rays through a semantic octree into SRLE runs (Def. 3): one tree lookup per
/// leaf (or unknown cube, which carries the prior h_0) a ray crosses, consecutive
/// leaves with equal log-odds merged. The elements are those octomap's
/// computeRayKeys visits from the origin to origin + max_range * direction (the same
/// 3-D DDA of Amanatides & Woo, walked here one element at a time), plus the end voxel.
class SrleRayCaster {
 public:
  explicit SrleRayCaster(const SemanticOcTree& tree)
      : tree_(tree), prior_occupancy_(tree.prior().occupancyLogOdds()) {}

  /// Stops a ray once the probability that it gets any farther (the product of
  /// p(free) over its elements) drops below exp(log_free_limit): what lies beyond
  /// adds less than that fraction to its information (Prop. 3's rho). -inf: never.
  void setLogFreeLimit(double log_free_limit) { log_free_limit_ = log_free_limit; }

  /// An empty ray when the origin is outside the map's key range, or the direction
  /// or max_range is not a positive finite value. `element_keys`, when given,
  /// receives the keys of the elements in order.
  SrleRay cast(const octomap::point3d& origin, const octomap::point3d& direction, double max_range,
               std::vector<octomap::OcTreeKey>* element_keys = nullptr) const;

 private:
  const SemanticOcTree& tree_;
  double prior_occupancy_;
  double log_free_limit_ = -std::numeric_limits<double>::infinity();
};

/// One ray with a caster of its own.
inline SrleRay castSrleRay(const SemanticOcTree& tree, const octomap::point3d& origin,
                           const octomap::point3d& direction, double max_range) {
  return SrleRayCaster(tree).cast(origin, direction, max_range);
}

}  // namespace roam

#endif
