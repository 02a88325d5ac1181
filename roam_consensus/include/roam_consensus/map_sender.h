#ifndef ROAM_CONSENSUS_MAP_SENDER_H
#define ROAM_CONSENSUS_MAP_SENDER_H

#include <cstdint>
#include <vector>

#include "roam_consensus/team_mean_map.h"
#include "semantic_octomap/map_codec.h"

namespace roam {

/// The log-odds step of map messages (MapEncodeOptions::log_odds_step) and of the
/// consensus state they carry (MapConsensusOptions::log_odds_step).
constexpr float kMapMessageLogOddsStep = 1.0f / 128.0f;

struct MapSenderOptions {
  /// Leaves whose class log-odds moved by at most this since the receivers' copy wait
  /// (MapDeltaOptions). Consensus moves every shared leaf a little at each integration;
  /// 0.01 keeps those ripples off the link, and the receivers' copy within 0.01 of the
  /// map.
  MapDeltaOptions delta{0.01f};
  /// Log-odds go out as multiples of 1/128 (MapEncodeOptions::log_odds_step): the
  /// receivers' copy is then up to 0.004 off, within delta.min_change, and a team run's
  /// map messages are about half as large as with f32 values.
  MapEncodeOptions encode{true, 3, false, kMapMessageLogOddsStep};
  /// Every full_period-th message is the full map; 0: only the first and those after
  /// restart(). A neighbour that joined late or lost a message (NeighbourMapBuffer
  /// refuses a delta after a gap) asks for a full map (roam/Consensus restarts the
  /// sender for it), so periodic full maps are not needed to recover: in the 12 m office
  /// one every 12 rounds was 630 kB a minute, about half of what a robot sent. 1: always full.
  int full_period = 0;
  /// Throws std::invalid_argument naming the bad option: full_period < 0, min_change < 0,
  /// a bad log_odds_step, or a log_odds_step above min_change (every quantised leaf would
  /// differ from the receivers' copy by more than min_change and go out in every delta).
  void validate() const;
};

/// One message for roam/SemanticOctomap.
struct MapMessage {
  uint64_t version = 0;  ///< map_version: 1, 2, ... per sender; a delta refers to version - 1
  bool delta = false;
  /// A delta against the team's mean map of the round before (TeamMeanMap), not
  /// against the sender's message before.
  bool predicted = false;
  std::vector<uint8_t> payload;  ///< data, codec MapCodec::kName
};

/// The sending end of one map link (or of a topic all neighbours subscribe): every
/// t_m^pub, encode() gives the map as a delta of the leaves changed by more than
/// delta.min_change since the version the receivers last got (the first message, every
/// full_period-th if set and the one after restart() are full). It keeps the receivers' copy
/// (MapCodec::encodeDelta) and assumes every message arrives; a receiver that missed
/// one waits for the next full map.
class MapSender {
 public:
  /// Throws std::invalid_argument for bad options.
  MapSender(const SemanticOcTreeOptions& map, const MapSenderOptions& options = {});

  /// `map` must have the parameters given at construction (std::invalid_argument).
  /// `prediction`: the team's mean map of the round before, which every receiver holds
  /// as well: a delta then refers to it instead of to the receivers' copy of the last
  /// message (MapMessage::predicted); a full message ignores it.
  MapMessage encode(const SemanticOcTree& map, const TeamMeanMap* prediction = nullptr);
  /// The next message is full (a neighbour joined, a link came back). Until then
  /// receiversCopy() stays what the last message left.
  void restart() { full_next_ = true; }
  uint64_t version() const { return version_; }
  /// What the receivers hold after the last message: the robot's side of the
  /// consensus step (MapConsensus::integrate).
  const SemanticOcTree& receiversCopy() const { return reference_; }

 private:
  MapSenderOptions options_;
  SemanticOcTree reference_;  ///< what the receivers hold
  uint64_t version_ = 0;
  bool full_next_ = false;
};

}  // namespace roam

#endif
