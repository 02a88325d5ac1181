#ifndef SEMANTIC_OCTOMAP_MAP_STATISTICS_H
#define SEMANTIC_OCTOMAP_MAP_STATISTICS_H

#include <cstdint>
#include <utility>
#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// The class PMF of a cell, eq. (3.4): softmax of [0 (free), h_1, ..., h_K]. The
/// `others_count` classes not stored share `others` equally.
struct ClassPmf {
  double free = 0.0;
  std::vector<std::pair<uint16_t, double>> stored;  ///< same order as the semantics
  double others = 0.0;                              ///< total of the classes not stored
  int others_count = 0;
};

ClassPmf classPmf(const SemanticLogOdds& semantics, int num_classes);

/// Shannon entropy of a cell, eq. (4.12), in nats.
double cellEntropy(const SemanticLogOdds& semantics, int num_classes);

struct MapStatistics {
  size_t leaves = 0;
  size_t inner_nodes = 0;
  size_t memory_bytes = 0;
  /// Known volume in finest-resolution voxels (a leaf at depth d counts 8^(16-d)).
  double voxels = 0.0;
  /// Sec. 6.6.2: the sum of the voxels' entropies over their number, in nats.
  double normalised_entropy = 0.0;
};

MapStatistics computeStatistics(const SemanticOcTree& tree);

}  // namespace roam

#endif
