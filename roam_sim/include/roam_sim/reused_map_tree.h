#ifndef ROAM_SIM_REUSED_MAP_TREE_H
#define ROAM_SIM_REUSED_MAP_TREE_H

#include <memory>

#include "semantic_octomap/class_palette.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace sim {

/// The one tree that full maps are decoded into, refilled map after map.
///
/// roam/GroundTruthMetrics decodes a robot's whole map every few seconds. A new tree per
/// map made and freed ~10^5 small nodes (each with its class entries) every time, and
/// glibc kept a varying share of those pages after freeing them: the metrics managers'
/// RSS moved between levels 2-4 MiB apart over a 30-minute soak. Refilling the same tree
/// reuses the freed chunks at once, so the process stays at the largest map's size.
class ReusedMapTree {
 public:
  /// Maps must have this palette (the caller checks the ids before load()).
  explicit ReusedMapTree(ClassPalette palette);

  /// The tree holding exactly the leaves of `map` (a full map, not a delta: throws
  /// std::invalid_argument), at its resolution and K_s; a new tree only when those differ
  /// from the previous map's. Throws like SemanticOcTreeOptions::validate() and
  /// MapCodec::apply(); the tree is then empty. Valid until the next load().
  const SemanticOcTree& load(const MapCodec::Decoded& map);

 private:
  ClassPalette palette_;
  std::unique_ptr<SemanticOcTree> tree_;
};

}  // namespace sim
}  // namespace roam

#endif
