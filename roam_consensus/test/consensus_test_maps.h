#ifndef ROAM_CONSENSUS_TEST_CONSENSUS_TEST_MAPS_H
#define ROAM_CONSENSUS_TEST_CONSENSUS_TEST_MAPS_H

// Synthetic observations for the map consensus tests: each robot's batches of voxel
// observations (Alg. 1 input), applied to its own map and to a central map.

#include <random>
#include <vector>

#include "semantic_octomap/morton.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace test_maps {

/// K = 5 classes, K_s = 3 (or `stored`), 0.2 m.
inline SemanticOcTreeOptions mapOptions(int stored = 3) {
  SemanticOcTreeOptions o;
  o.resolution = 0.2;
  o.num_stored_classes = stored;
  std::vector<SemanticClass> classes;
  for (uint16_t id = 1; id <= 5; ++id) classes.push_back({id, "c" + std::to_string(id), {}});
  o.palette = ClassPalette(classes);
  return o;
}

using Batch = std::vector<VoxelObservation>;

/// Observations of the voxels whose centres lie in [x0, x1) x [y0, y1) x [0, 0.8):
/// per voxel, by a seeded draw, 1-4 misses, 1-3 hits of one class, or hits of two or
/// three classes (the stored classes then differ between voxels); a block of free space
/// seen alike in every voxel, so the tree prunes it. One batch per round of sightings.
inline std::vector<Batch> observeBox(const SemanticOcTree& tree, double x0, double y0, double x1, double y1,
                                     uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Batch> rounds(4);
  const double r = tree.getResolution();
  for (double x = x0 + r / 2; x < x1; x += r)
    for (double y = y0 + r / 2; y < y1; y += r)
      for (double z = r / 2; z < 0.8; z += r) {
        const uint64_t morton = mortonCode(tree.coordToKey(x, y, z));
        const bool free_block = x - x0 < 0.8 && y - y0 < 0.8;
        const int kind = free_block ? 0 : static_cast<int>(rng() % 4);
        const int count = free_block ? 4 : 1 + static_cast<int>(rng() % 3);
        for (int i = 0; i < count; ++i) {
          uint16_t label = kFreeClassId;
          if (kind == 1) label = 1 + (seed % 5);
          if (kind >= 2) label = static_cast<uint16_t>(1 + rng() % (kind == 2 ? 2 : 5));
          rounds[i].push_back({morton, label, false, {}});
        }
      }
  return rounds;
}

inline void apply(std::vector<Batch> batches, SemanticOcTree& tree) {
  for (Batch& b : batches) tree.integrateObservations(b);
}

}  // namespace test_maps
}  // namespace roam

#endif
