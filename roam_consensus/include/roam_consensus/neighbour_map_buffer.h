#ifndef ROAM_CONSENSUS_NEIGHBOUR_MAP_BUFFER_H
#define ROAM_CONSENSUS_NEIGHBOUR_MAP_BUFFER_H

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "roam_consensus/map_consensus.h"
#include "semantic_octomap/map_codec.h"

namespace roam {

/// The receiving end of the neighbours' maps (Sec. 6.6.1): every message is applied to
/// that neighbour's copy of its map (full replaces, delta overwrites its leaves), and
/// the neighbours heard from since the last integration are handed to MapConsensus
/// every t_m^int, which clears the buffer. The copies stay: later deltas build on them.
class NeighbourMapBuffer {
 public:
  explicit NeighbourMapBuffer(const SemanticOcTreeOptions& map, const MapDecodeLimits& limits = {});

  /// A MapSender message of `neighbour`. Throws std::runtime_error, leaving the copy as
  /// it was, for an undecodable payload or one of other map parameters; for a delta
  /// without the version before it (none yet, or one missed) it drops the copy and
  /// throws, and the neighbour counts again from its next full map.
  void receive(int neighbour, uint64_t version, const uint8_t* data, size_t size);

  /// The neighbours heard from since the last call, ascending, with their maps (valid
  /// until the next receive() or forget() of that neighbour); clears the buffer.
  std::vector<NeighbourMap> takeFresh();

  /// Drops a neighbour's copy (it left the team or restarted).
  void forget(int neighbour) { neighbours_.erase(neighbour); }
  /// The neighbour's map as last received, or nullptr.
  const SemanticOcTree* map(int neighbour) const;

 private:
  struct Neighbour {
    std::unique_ptr<SemanticOcTree> map;
    uint64_t version = 0;
    bool fresh = false;
  };
  SemanticOcTreeOptions options_;
  MapDecodeLimits limits_;
  std::map<int, Neighbour> neighbours_;
};

}  // namespace roam

#endif
