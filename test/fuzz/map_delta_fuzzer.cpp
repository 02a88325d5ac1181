// libFuzzer target: a peer's map message as roam/Consensus takes it in (onPeerMap,
// then onMapIntegrate), from the bytes of a serialized roam/SemanticOctomap: the
// message gate, checkMapMessage, the round of its stamp, NeighbourMapBuffer::receive onto
// the peer's copy (a delta of version 2 applies to the version 1 the robot holds, of the
// round before the message's; a predicted one to the team's mean map of that round, the
// robot's own map and that version 1) and one MapConsensus integration of that round with the team map. A message the gate admits is either refused with
// std::runtime_error or integrated, without a crash, a sanitizer report or another
// exception. Built and run by scripts/fuzz.
#include <roam/SemanticOctomap.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fixtures.h"
#include "roam_consensus/map_consensus.h"
#include "roam_consensus/neighbour_map_buffer.h"
#include "roam_consensus/ros/consensus_messages.h"
#include "roam_consensus/team_mean_map.h"
#include "ros_bytes.h"

namespace {

const roam::SemanticOcTree& own() {
  static const auto tree = roam::fuzz::ownMap();
  return *tree;
}

/// Version 1 of the peer's map, as its MapSender sent it.
const roam::MapMessage& peerVersion1() {
  static const roam::MapMessage m =
      roam::MapSender(own().options(), roam::fuzz::teamNode().sender).encode(*roam::fuzz::peerMap());
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  roam::SemanticOctomap msg;
  if (!roam::fuzz::fromBytes(data, size, msg)) return 0;
  const roam::ConsensusNodeOptions& node = roam::fuzz::teamNode();
  const std::optional<int> sender = roam::fuzz::admitFromPeer(msg, node.max_map_bytes);
  if (!sender) return 0;
  const roam::SemanticOcTreeOptions& options = own().options();
  roam::MapDecodeLimits limits;
  limits.max_body_bytes = 1u << 20;  // keeps every run fast (map_codec fuzzes the limit)
  roam::NeighbourMapBuffer received(options, limits);
  const roam::MapMessage& base = peerVersion1();
  const roam::MapRounds rounds(node.map_publish_period, node.map_integrate_delay);
  int64_t round = 0;
  try {
    roam::checkMapMessage(msg, options);
    round = roam::mapRoundFromMsg(msg, rounds);
    received.receive(*sender, base.version, round - 1, base.payload.data(), base.payload.size());
    received.setRoundMean(std::make_shared<const roam::TeamMeanMap>(
        round - 1, std::vector<const roam::SemanticOcTree*>{&own(), received.map(*sender)}, options));
    received.receive(*sender, msg.map_version, round, msg.data.data(), msg.data.size(), msg.is_predicted);
  } catch (const std::runtime_error&) {
    return 0;
  }
  roam::MapConsensus consensus(node.map, options, roam::fuzz::teamGraph(), node.self);
  consensus.integrate(own(), own(), received.takeRound(round).maps);
  roam::SemanticOcTree team(options);
  consensus.teamMap(own(), team);
  return 0;
}
