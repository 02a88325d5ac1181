#ifndef SSMI_PLANNER_SRLE_RAY_H
#define SSMI_PLANNER_SRLE_RAY_H

#include <octomap/octomap_types.h>

#include <array>
#include <cstdint>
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

  /// Adds `width` elements of log-odds `h` at the far end: to the last run when its
  /// log-odds equal h (Def. 3), else as a new run.
  void append(int width, const SemanticLogOdds* h) {
    elements += width;
    if (!runs.empty()) {
      // operator== with its cheap tests first: neighbouring leaves mostly differ there.
      const SemanticLogOdds& last = *runs.back().log_odds;
      if (&last == h || (last.size() == h->size() && last.others() == h->others() && last == *h)) {
        runs.back().width += width;
        return;
      }
    }
    runs.push_back({width, h});
  }
};

/// A ray cast once, as the key offsets of its elements from its origin voxel. Added
/// to the key of another origin with the same position inside its voxel, they are
/// exactly the elements of the same ray from there: rays precomputed once per
/// orientation and translated per viewpoint (Sec. 5.4).
struct RayKeyOffsets {
  std::vector<std::array<int32_t, 3>> offsets;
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

  /// The elements cast() visits from `origin`, as offsets from its key (empty in the
  /// cases cast() returns an empty ray).
  RayKeyOffsets keyOffsets(const octomap::point3d& origin, const octomap::point3d& direction, double max_range) const;
  /// The ray `offsets` translated to the voxel `origin_key`: the same runs as cast()
  /// from the translated origin. It ends early where it would leave the key range.
  SrleRay cast(const octomap::OcTreeKey& origin_key, const RayKeyOffsets& offsets) const;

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
