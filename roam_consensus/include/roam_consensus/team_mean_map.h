#ifndef ROAM_CONSENSUS_TEAM_MEAN_MAP_H
#define ROAM_CONSENSUS_TEAM_MEAN_MAP_H

#include <cstdint>
#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// The mean of the whole team's exchanged maps of one round, voxel by voxel over the
/// union of their leaves (unknown space at the prior h_0, as Alg. 6 line 4 takes it),
/// truncated to K_s. On the complete graph with eps_m = 1 and Metropolis weights
/// (A_ij = 1/|V| for every j, i included) line 4 takes every robot's state there: up to
/// the rounding band of MapConsensusOptions::log_odds_step (at most (|V|-1)/|V| x 1.5
/// steps) and the evidence the robot gathered after it sent. Every robot holds the
/// same maps of a round (its own as MapSender::receiversCopy, the others' as its
/// NeighbourMapBuffer holds them) and sums them in the same order, so every robot
/// computes the same mean, float for float. A robot can then send its next map as a
/// delta against the mean (MapSender::encode's `prediction`) and every receiver can
/// rebuild it (NeighbourMapBuffer::receive): the delta holds what the robot saw since
/// and no longer the neighbours' news that the step carried into its state, which each
/// neighbour sent itself (71 % of the leaves of a delta in the village; README,
/// consensus "Predicted deltas").
class TeamMeanMap {
 public:
  /// `maps`: every robot's map of the round, in ascending robot order (the order of
  /// the sum), all of the parameters of `map`. Throws std::invalid_argument for none
  /// or a map of other parameters.
  TeamMeanMap(int64_t round, const std::vector<const SemanticOcTree*>& maps, const SemanticOcTreeOptions& map);

  int64_t round() const { return round_; }
  /// Replaces `out`'s content by the mean (its parameters must be the maps';
  /// std::invalid_argument otherwise).
  void writeTo(SemanticOcTree& out) const;

 private:
  int64_t round_;
  SemanticOcTreeOptions map_;
  std::vector<LeafAssignment> leaves_;
};

}  // namespace roam

#endif
