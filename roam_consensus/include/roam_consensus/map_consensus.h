#ifndef ROAM_CONSENSUS_MAP_CONSENSUS_H
#define ROAM_CONSENSUS_MAP_CONSENSUS_H

#include <string>
#include <utility>
#include <vector>

#include "roam_consensus/communication_graph.h"
#include "roam_consensus/leaf_field.h"
#include "roam_consensus/log_odds_expansion.h"
#include "roam_consensus/map_sender.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// The local step that follows the consensus step of Alg. 6.
enum class MapLocalStep {
  /// Dynamic average consensus of each robot's own accumulated Bayesian evidence
  /// e^i = h_own^i - h_0: the exchanged state s^i tracks the team's mean evidence, and
  /// the team map h_0 + |V| s^i is, at consensus, the map a central computer would
  /// build from every robot's observations.
  kEvidence,
  /// Alg. 6 lines 6-11: ascent on f^i(h) = -KL(sigma(h) || q_t^i) of (6.15) with
  /// alpha_m^(k) = gradient_step / (k + 1). At consensus every robot holds the mean of
  /// the robots' log q_t^i, not their combined evidence.
  kGradient,
};
/// "evidence" | "gradient"; throws std::invalid_argument.
MapLocalStep mapLocalStepFromString(const std::string& name);

/// Sec. 6.4 and Table 6.1. Which local step is the default and why: README
/// (roam_consensus), measured by test_map_consensus and bench_consensus.
struct MapConsensusOptions {
  MapLocalStep local_step = MapLocalStep::kEvidence;
  /// eps_m. Table 6.1 has 0.1: a pair of robots then closes a tenth of its gap per
  /// round, and every shared leaf moves by more than MapSenderOptions::min_change for
  /// tens of rounds, so every delta holds the whole shared map. In rounds (MapRounds)
  /// 1 is exact averaging on a full graph (Metropolis A_ii = 1/|V|) and the fastest
  /// step on the others: bench_consensus measures the bytes per round of both.
  double consensus_step = 1.0;
  double gradient_step = 1.0;   ///< alpha_m^(k) = gradient_step / (k + 1) (Table 6.1: 1 / (k + 1)); `gradient` only
  /// The step the messages carry log-odds in (MapSenderOptions::encode, 0 for f32).
  /// Line 4 leaves out differences of up to 1.5 steps between two robots' messages:
  /// the states below them differ by less than a step, by rounding, and correcting
  /// them moved the states of a team without new data by a step in every round for ever
  /// (each robot's state keeps what its last message rounded away, so the messages of
  /// equal states need not be equal), the deltas never empty. At rest the team maps
  /// then differ by up to |V| x 1.5 steps per class (0.035 for 3 robots); with 0 they
  /// agree exactly. The sum of the states stays the sum of the evidence (the edge's
  /// two ends leave out the same difference).
  float log_odds_step = kMapMessageLogOddsStep;

  /// Throws std::invalid_argument unless 0 <= eps_m <= 1 (then the step is a convex
  /// combination, A being row-stochastic), gradient_step >= 0 and 0 <= log_odds_step <= 1.
  void validate() const;
};

/// A neighbour's exchanged map for one integration (NeighbourMapBuffer::takeRound).
struct NeighbourMap {
  int robot;
  const SemanticOcTree* map;
};

struct MapIntegration {
  /// Per integrated neighbour j: phi_ij = A_ij sum over voxels |h^j - h^i|^2 (6.2)
  /// between the two robots' team maps before the step, clamped as teamMap() writes
  /// them (unknown = h_0; a pruned leaf counts its voxels).
  std::vector<std::pair<int, double>> discrepancy;
};

/// Alg. 6 on the leaves of semantic octrees, one robot's side. Every round (MapRounds)
/// the robot integrates the maps its neighbours sent for the round (Sec. 6.6.1): over
/// the union of the leaves, unknown space being the prior h_0 of the trees (the value
/// they give a new voxel, DESIGN §5), the consensus step in difference form
/// h_i + eps_m sum_j A_ij (h_j - h_i) (line 4), then the local step.
///
/// Inputs are the robot's own map (its Alg. 1 tree of its own observations only), the
/// map it sent for the round as its neighbours hold it (MapSender::receiversCopy) and
/// the neighbours' maps of the round; the robot keeps one consensus state, a field of
/// full K-class vectors (LogOddsExpansion: expanded on reading, truncated to K_s on
/// writing). exchangedMap() is what it sends (MapSender), teamMap() what it plans on
/// and reports. The step takes h_i from the sent map, not from the robot's state: both
/// ends of an edge then add opposite amounts (A symmetric), whatever the robot observed
/// since it sent and however far MapDeltaOptions::min_change let its neighbours' copy
/// lag.
///
/// `evidence`: the state is the running sum y^i of the consensus corrections, the
/// exchanged map h_0 + s^i with s^i = y^i + e^i, and the step
///   y^i <- y^i + eps_m sum_j A_ij (s^j - s^i)
/// is line 4 on s with the robot's new evidence entering s by itself (the corrections
/// of an edge cancel: the sum of the s^i stays the sum of the e^i), after which y^i is
/// set so that s^i is what a K_s message carries (LogOddsExpansion::truncate and
/// expand): a remainder below the K_s largest classes that no neighbour sees would keep
/// such voxels moving for ever. With K_s = K that changes nothing and the sum is exact;
/// otherwise it holds up to that truncation. The team map is
/// h_0 + |V| s^i, clamped. Until consensus, evidence a robot gathered recently weighs
/// up to |V| times in its own team map (and less in its neighbours'); with no new data
/// the gap closes geometrically (in one round on a full graph with eps_m = 1).
///
/// `gradient`: the state is h^i itself (a voxel enters it with the robot's own value,
/// Alg. 6's h^(0)), exchanged as is, and after line 4 comes lines 6-11 towards
/// log q_t^i = the robot's own map (6.13 with t = 1: a robot keeps the product of its
/// inverse observation models, the Alg. 1 tree, not their geometric mean over its t
/// frames, which would fade every voxel towards h_0 as the robot drives on).
class MapConsensus {
 public:
  /// `map` gives the palette, K_s, resolution and h_0 of every map involved; throws
  /// std::invalid_argument for bad options or a robot outside the graph.
  MapConsensus(const MapConsensusOptions& options, const SemanticOcTreeOptions& map, const CommunicationGraph& graph,
               int self);

  const MapConsensusOptions& options() const { return options_; }
  /// Integrations so far: k of alpha_m^(k).
  int iterations() const { return iterations_; }
  const LeafField& state() const { return state_; }

  /// One integration (Alg. 6 lines 3-12 for every leaf). `sent`: this robot's
  /// exchanged map of the round as the neighbours hold it; `neighbours` are graph
  /// neighbours of this robot with their exchanged maps of the same round. Throws
  /// std::invalid_argument for another robot, a repeated one or maps of other parameters.
  MapIntegration integrate(const SemanticOcTree& own, const SemanticOcTree& sent,
                           const std::vector<NeighbourMap>& neighbours);

  /// The map to send to the neighbours, into `out` (replaced; same parameters).
  void exchangedMap(const SemanticOcTree& own, SemanticOcTree& out) const;
  /// The robot's estimate of the team's map, clamped to the sensor model's limits.
  void teamMap(const SemanticOcTree& own, SemanticOcTree& out) const;

 private:
  void checkMap(const SemanticOcTree& tree, const char* what) const;
  /// Writes, per piece of [own, state], value(own values or nullptr, state values or
  /// nullptr, out) into `out`, clamped when asked.
  template <class F>
  void writeMap(const SemanticOcTree& own, SemanticOcTree& out, bool clamp, F&& value) const;

  MapConsensusOptions options_;
  SemanticOcTreeOptions map_;
  LogOddsExpansion expansion_;
  std::vector<float> prior_;  ///< h_0, expanded
  float clamp_min_, clamp_max_;
  const CommunicationGraph graph_;
  int self_;
  LeafField state_;
  int iterations_ = 0;
};

}  // namespace roam

#endif
