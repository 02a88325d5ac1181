#ifndef ROAM_CONSENSUS_MAP_DISCREPANCY_H
#define ROAM_CONSENSUS_MAP_DISCREPANCY_H

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// How far apart two maps of the same parameters are, over the union of their voxels
/// with unknown space at the trees' prior h_0, on the full class log-odds vectors
/// (LogOddsExpansion).
struct MapDifference {
  double max_abs = 0.0;  ///< the largest |h_a - h_b| of any class in any voxel
  double squared = 0.0;  ///< sum over voxels of |h_a - h_b|^2: one edge's d^2 in phi (6.2) without A_ij
};

/// Throws std::invalid_argument for maps of other resolutions, K_s, palettes or priors.
MapDifference compareMaps(const SemanticOcTree& a, const SemanticOcTree& b);

}  // namespace roam

#endif
