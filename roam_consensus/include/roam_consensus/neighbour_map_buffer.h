#ifndef ROAM_CONSENSUS_NEIGHBOUR_MAP_BUFFER_H
#define ROAM_CONSENSUS_NEIGHBOUR_MAP_BUFFER_H

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "roam_consensus/map_consensus.h"
#include "roam_consensus/team_mean_map.h"
#include "semantic_octomap/map_codec.h"

namespace roam {

/// The receiving end of the neighbours' maps (Sec. 6.6.1): every message is applied to
/// that neighbour's copy of its map (full replaces, delta overwrites its leaves), and
/// at each round's integration (MapRounds) the neighbours whose newest message is of
/// that round are handed to MapConsensus; the round is then over for every neighbour.
/// The copies stay: later deltas build on them.
class NeighbourMapBuffer {
 public:
  explicit NeighbourMapBuffer(const SemanticOcTreeOptions& map, const MapDecodeLimits& limits = {});

  /// A MapSender message of `neighbour`, sent for `round`; `predicted`: a delta against
  /// the team's mean map of round - 1 (MapMessage::predicted, setRoundMean). Throws
  /// std::runtime_error, leaving the copy as it was, for an undecodable payload or one
  /// of other map parameters; for a delta without the version before it (none yet, or
  /// one missed), or a predicted one without that round's mean (this robot did not have
  /// every robot's map of it), it drops the copy and throws, and the neighbour counts
  /// again from its next full map.
  void receive(int neighbour, uint64_t version, int64_t round, const uint8_t* data, size_t size,
               bool predicted = false);

  /// The team's mean map of a round, the base of the predicted deltas of the next
  /// (replaces the one before; nullptr: none, as after a round without every robot).
  void setRoundMean(std::shared_ptr<const TeamMeanMap> mean) { round_mean_ = std::move(mean); }

  struct RoundMaps {
    /// The neighbours whose newest message is of the round, ascending, with their maps
    /// (valid until the next receive() or forget() of that neighbour).
    std::vector<NeighbourMap> maps;
    /// (neighbour, round) of those heard from since the last call whose newest message
    /// is of another round: it came too late, or their clock or t_m^pub differ.
    std::vector<std::pair<int, int64_t>> other_round;
  };
  /// The maps to integrate in `round`; every message received so far is then used up.
  RoundMaps takeRound(int64_t round);

  /// Drops a neighbour's copy (it left the team or restarted).
  void forget(int neighbour) {
    neighbours_.erase(neighbour);
    awaiting_full_.erase(neighbour);
  }
  /// The neighbours, ascending, whose last message was a delta this buffer could not
  /// apply and that have sent no full map since: the receiver asks them for one
  /// (LedgerMessage full_map_from) instead of waiting for a periodic full map.
  std::vector<int> awaitingFullMap() const { return {awaiting_full_.begin(), awaiting_full_.end()}; }
  /// The neighbour's map as last received, or nullptr.
  const SemanticOcTree* map(int neighbour) const;

 private:
  struct Neighbour {
    std::unique_ptr<SemanticOcTree> map;
    uint64_t version = 0;
    int64_t round = 0;
    bool fresh = false;
  };
  SemanticOcTreeOptions options_;
  MapDecodeLimits limits_;
  std::map<int, Neighbour> neighbours_;
  std::set<int> awaiting_full_;
  std::shared_ptr<const TeamMeanMap> round_mean_;
};

}  // namespace roam

#endif
