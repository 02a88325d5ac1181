#ifndef ROAM_CONSENSUS_LOG_ODDS_EXPANSION_H
#define ROAM_CONSENSUS_LOG_ODDS_EXPANSION_H

#include <vector>

#include "roam_consensus/leaf_field.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// Between a cell's compressed log-odds (SemanticLogOdds: K_s classes plus `others`,
/// Sec. 3.4) and the full vector of its K palette classes that consensus averages
/// (Sec. 6.4, eq. 6.14).
///
/// expand() gives every class not stored an even share of `others`,
/// others - log(K - K_stored): the uniform split Alg. 1 (alpha) and Alg. 2 assume.
/// truncate() keeps the K_s largest classes (ties: smaller id first, the order
/// SemanticLogOdds keeps), except those equal to the largest class left out, and merges
/// the rest into others = log sum exp; equal classes (the prior, free space) are thus
/// stored as none, as Alg. 1 stores them, and clamp alike. So
/// truncate(expand(s)) == s up to rounding, and expand(truncate(h)) == h whenever the
/// classes beyond the K_s largest are equal; otherwise the difference among the weakest
/// classes is lost, as Alg. 1 line 11 loses it when a class drops out.
class LogOddsExpansion {
 public:
  LogOddsExpansion(const ClassPalette& palette, int num_stored_classes);

  int numClasses() const { return static_cast<int>(ids_.size()); }

  /// h[k] for palette class k.
  void expand(const SemanticLogOdds& s, float* h) const;
  SemanticLogOdds truncate(const float* h) const;

  /// Every leaf of `tree`, expanded (pruned leaves stay whole cubes).
  LeafField field(const SemanticOcTree& tree) const;

 private:
  const ClassPalette palette_;
  std::vector<uint16_t> ids_;
  int num_stored_;
};

/// Whether two maps hold the same kind of values (resolution, K_s, palette ids, prior):
/// what averaging, comparing or merging them needs.
bool sameMapParameters(const SemanticOcTreeOptions& a, const SemanticOcTreeOptions& b);

}  // namespace roam

#endif
