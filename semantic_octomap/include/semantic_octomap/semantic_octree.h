#ifndef SEMANTIC_OCTOMAP_SEMANTIC_OCTREE_H
#define SEMANTIC_OCTOMAP_SEMANTIC_OCTREE_H

#include <octomap/OccupancyOcTreeBase.h>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "semantic_octomap/class_palette.h"
#include "semantic_octomap/semantic_model.h"
#include "semantic_octomap/semantic_octree_node.h"

namespace roam {

/// Parameters of a semantic map, with the defaults of DESIGN §4 / Sec. 3.5.
struct SemanticOcTreeOptions {
  double resolution = 0.2;      ///< leaf edge length [m]
  int num_stored_classes = 3;   ///< K_s (1..8)
  SemanticSensorModel sensor_model;
  ClassPalette palette;         ///< the occupied classes (K = palette.size())

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// One voxel's observation in a batch: a miss (class_id == kFreeClassId) or a hit
/// labelled class_id, with an optional colour for the end point.
struct VoxelObservation {
  uint64_t morton;   ///< mortonCode() of the voxel's key
  uint16_t class_id;
  bool has_colour;
  Rgb colour;
};

/// One leaf for SemanticOcTree::assignLeaves(): the Morton code (morton.h) of the first
/// finest-level voxel of its cube, which a leaf at `depth` aligns to a multiple of
/// 8^(16 - depth), and its semantics.
struct LeafAssignment {
  uint64_t morton;
  uint8_t depth;
  SemanticLogOdds semantics;
};

/// The multi-class octree of Sec. 3.4: OctoMap's occupancy octree whose nodes carry
/// SemanticLogOdds, updated by Alg. 1, fused child -> parent by Alg. 2, pruned when
/// 8 leaf children are identical. Registered in OctoMap's factory as "SemanticOcTree".
class SemanticOcTree : public octomap::OccupancyOcTreeBase<SemanticOcTreeNode> {
 public:
  /// Default options at this resolution (used by OctoMap's factory).
  explicit SemanticOcTree(double resolution);
  explicit SemanticOcTree(const SemanticOcTreeOptions& options);
  /// OctoMap's tree copy constructor copies nodes with the base node type.
  SemanticOcTree(const SemanticOcTree&) = delete;
  SemanticOcTree& operator=(const SemanticOcTree&) = delete;

  SemanticOcTree* create() const override { return new SemanticOcTree(resolution); }
  std::string getTreeType() const override { return "SemanticOcTree"; }

  const SemanticOcTreeOptions& options() const { return options_; }
  const SemanticModel& model() const { return model_; }
  const ClassPalette& palette() const { return options_.palette; }
  /// Replaces all parameters; allowed only while the tree is empty (throws
  /// std::logic_error otherwise, std::invalid_argument for bad options).
  void setOptions(const SemanticOcTreeOptions& options);

  /// h_0: the log-odds of unknown space, also given to every new voxel.
  const SemanticLogOdds& prior() const { return prior_; }

  /// Applies each observation to its voxel (at most one per voxel; the vector is
  /// sorted in place). The tree is descended once for the whole batch; inner nodes
  /// are fused (Alg. 2) and pruned on the way back up. Class ids must be in the
  /// palette (callers check; see LabelledCloudIntegrator).
  void integrateObservations(std::vector<VoxelObservation>& observations);
  /// Single-voxel conveniences over integrateObservations().
  void integrateMiss(const octomap::OcTreeKey& key);
  void integrateHit(const octomap::OcTreeKey& key, uint16_t class_id);

  /// Sets every known voxel inside the axis-aligned box [min, max] to saturated free
  /// space (as octomap_server's clear_bbx); leaves crossing the box border are split,
  /// unknown space stays unknown. Returns the number of nodes set free.
  size_t clearToFree(const octomap::point3d& min, const octomap::point3d& max);

  /// Recomputes every inner node (value = max child, semantics by Alg. 2). Needed
  /// only after occupancy-only updates through the OccupancyOcTreeBase API.
  void updateInnerOccupancy();

  bool isNodeCollapsible(const SemanticOcTreeNode* node) const override;
  /// Includes the class entries each node keeps on the heap.
  size_t memoryUsage() const override;

  /// Checks a node's semantics against this tree (palette, K_s, `others`
  /// consistency); throws std::runtime_error naming `what`.
  void validateSemantics(const SemanticLogOdds& s, const std::string& what) const;

  /// Places decoded data at `key` / `depth` (creating or pruning what lies in the
  /// way). Inner nodes are not refreshed: call updateInnerOccupancy() afterwards.
  SemanticOcTreeNode* setLeaf(const octomap::OcTreeKey& key, unsigned depth, SemanticLogOdds semantics,
                              bool colour_set, Rgb colour);

  /// Replaces the whole content by `leaves` (sorted by Morton code, not overlapping) in
  /// one depth-first pass: identical leaf siblings are pruned and inner nodes fused
  /// (Alg. 2) on the way up; no colour is set. The semantics are moved out of `leaves`.
  /// Throws std::invalid_argument (tree unchanged) for unsorted, overlapping or
  /// misaligned leaves. Builders of whole maps (consensus) use it instead of setLeaf().
  void assignLeaves(std::vector<LeafAssignment>& leaves);

  /// .ot files: the tree parameters (K_s, sensor model, palette) precede the nodes.
  std::ostream& writeData(std::ostream& s) const override;
  /// Throws std::runtime_error on any inconsistency and leaves the tree empty.
  std::istream& readData(std::istream& s) override;
  /// Reads a whole .ot stream / file written by write(); throws std::runtime_error
  /// with a descriptive message (wrong tree type, truncated, invalid data).
  static std::unique_ptr<SemanticOcTree> read(std::istream& s);
  static std::unique_ptr<SemanticOcTree> readFile(const std::string& path);

 protected:
  /// Occupancy-only updates from the OccupancyOcTreeBase API shift every class
  /// equally, so leaves stay consistent (value == occupancy of the semantics).
  void updateNodeLogOdds(SemanticOcTreeNode* node, const float& update) const override;

 private:
  void sortByMorton(std::vector<VoxelObservation>& observations);
  /// Creates the root with the prior if the tree is empty; true when it did.
  bool ensureRoot();
  void integrateRange(SemanticOcTreeNode* node, bool just_created, unsigned depth,
                      VoxelObservation* begin, VoxelObservation* end);
  void applyObservation(SemanticOcTreeNode* leaf, const VoxelObservation& obs) const;
  void fuseChildren(SemanticOcTreeNode* node) const;
  void updateInnerRecurs(SemanticOcTreeNode* node, unsigned depth);
  /// Frees every node below `node`, whatever its depth, keeping the node count right.
  void deleteDescendants(SemanticOcTreeNode* node);
  void assignRange(SemanticOcTreeNode* node, unsigned depth, LeafAssignment* begin, LeafAssignment* end);
  size_t clearRecurs(SemanticOcTreeNode* node, unsigned depth, const octomap::point3d& centre,
                     const octomap::point3d& min, const octomap::point3d& max);
  void readNodesRecurs(std::istream& s, SemanticOcTreeNode* node, unsigned depth);

  SemanticOcTreeOptions options_;
  SemanticModel model_;
  SemanticLogOdds prior_;
  std::vector<VoxelObservation> sort_scratch_;  ///< reused by sortByMorton

  /// Registers the tree type with OctoMap's factory (as ColorOcTree does).
  class StaticMemberInitializer {
   public:
    StaticMemberInitializer();
    void ensureLinking() {}
  };
  static StaticMemberInitializer semantic_octree_member_init_;
};

}  // namespace roam

#endif
