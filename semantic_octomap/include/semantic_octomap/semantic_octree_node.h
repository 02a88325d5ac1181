#ifndef SEMANTIC_OCTOMAP_SEMANTIC_OCTREE_NODE_H
#define SEMANTIC_OCTOMAP_SEMANTIC_OCTREE_NODE_H

#include <octomap/OcTreeNode.h>

#include <iosfwd>

#include "semantic_octomap/class_palette.h"
#include "semantic_octomap/semantic_log_odds.h"

namespace roam {

/// An octree node of the semantic map (Sec. 3.4, Fig. 3.3c): OctoMap's occupancy
/// log-odds `value`, a display colour and the multi-class log-odds.
///
/// For leaves `value` always equals semantics().occupancyLogOdds(); inner nodes keep
/// OctoMap's conservative maximum over their children (so coarse occupancy queries
/// never miss an obstacle) and Alg. 2's fused semantics.
class SemanticOcTreeNode : public octomap::OcTreeNode {
 public:
  SemanticOcTreeNode() = default;
  /// OctoMap's node copy constructor re-creates children with the base type; nodes
  /// are therefore never copied, only their data (copyData).
  SemanticOcTreeNode(const SemanticOcTreeNode&) = delete;
  SemanticOcTreeNode& operator=(const SemanticOcTreeNode&) = delete;

  const SemanticLogOdds& semantics() const { return semantics_; }
  /// Sets the semantics and, consistently, the occupancy value.
  void setSemantics(SemanticLogOdds semantics) {
    semantics_ = std::move(semantics);
    setLogOdds(semantics_.occupancyLogOdds());
  }
  void integrateMiss(const SemanticModel& model) {
    semantics_.integrateMiss(model);
    setLogOdds(semantics_.occupancyLogOdds());
  }
  void integrateHit(uint16_t class_id, const SemanticModel& model) {
    semantics_.integrateHit(class_id, model);
    setLogOdds(semantics_.occupancyLogOdds());
  }

  bool isColourSet() const { return colour_set_; }
  Rgb colour() const { return colour_; }
  void setColour(Rgb c) {
    colour_ = c;
    colour_set_ = true;
  }
  /// Average an observed colour into the node (as ColorOcTree::averageNodeColor).
  void averageColour(Rgb c);

  /// Used by OctoMap when expanding and pruning (static dispatch from its templates).
  void copyData(const SemanticOcTreeNode& from);
  /// Occupancy, colour and semantics equal (tree comparison, tests).
  bool operator==(const SemanticOcTreeNode& rhs) const;

  /// Node data for .ot files: little-endian fields, validated on read.
  std::ostream& writeData(std::ostream& s) const;
  /// Throws std::runtime_error on truncated or invalid data.
  std::istream& readData(std::istream& s);

 private:
  // Rgb and the flag fill the tail padding of OcTreeNode (8-byte pointer + float).
  Rgb colour_;
  bool colour_set_ = false;
  SemanticLogOdds semantics_;
};

}  // namespace roam

#endif
