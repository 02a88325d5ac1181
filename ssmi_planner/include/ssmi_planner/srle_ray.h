#ifndef SSMI_PLANNER_SRLE_RAY_H
#define SSMI_PLANNER_SRLE_RAY_H

#include <octomap/octomap_types.h>

#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// One run of a semantic run-length encoded ray (Def. 3): `width` consecutive octree
/// elements (finest voxels) along the ray that share the multi-class log-odds.
struct SrleRun {
  int width;
  SemanticLogOdds log_odds;  ///< h_t of the run; the prior h_0 in unknown space
};

/// A ray cast through a semantic octree as SRLE runs, up to its maximum range.
struct SrleRay {
  std::vector<SrleRun> runs;
  int elements = 0;  ///< N: finest voxels along the ray (the sum of the widths)

  int numRuns() const { return static_cast<int>(runs.size()); }  ///< Q
};

/// Casts the ray origin + t * direction, t in [0, max_range], through the tree: one
/// tree lookup per leaf (or unknown cube, which carries the prior h_0) the ray
/// crosses, consecutive leaves with equal log-odds merged (Def. 3). The elements are
/// those octomap's computeRayKeys visits from origin to origin + max_range *
/// direction, plus the end voxel. Returns an empty ray when the origin is outside the map's key
/// range or the direction is not finite and non-zero.
/// `element_keys`, when given, receives the keys of the elements in order.
SrleRay castSrleRay(const SemanticOcTree& tree, const octomap::point3d& origin, const octomap::point3d& direction,
                    double max_range, std::vector<octomap::OcTreeKey>* element_keys = nullptr);

}  // namespace roam

#endif
