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
/// map made and freed its small nodes and their class entries (2.3 MB of nodes for a team
/// map of the office, heaptrack) every time, and glibc kept a varying share of those
/// pages: the metrics managers' RSS stepped by 3-5 MiB and stayed there in 30-minute
/// soaks. Refilling the same tree reuses the freed chunks at once; with it the soaks'
/// metrics managers grew by less than 3.5 % and did not step.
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
