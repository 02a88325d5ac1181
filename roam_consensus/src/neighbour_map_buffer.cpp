#include "roam_consensus/neighbour_map_buffer.h"

#include <stdexcept>
#include <string>

namespace roam {

NeighbourMapBuffer::NeighbourMapBuffer(const SemanticOcTreeOptions& map, const MapDecodeLimits& limits)
    : options_(map), limits_(limits) {
  map.validate();
}

void NeighbourMapBuffer::receive(int neighbour, uint64_t version, int64_t round, const uint8_t* data, size_t size,
                                 bool predicted) {
  const MapCodec::Decoded decoded = MapCodec::decode(data, size, limits_);
  auto it = neighbours_.find(neighbour);
  const auto drop = [&](const std::string& why) {
    if (it != neighbours_.end()) neighbours_.erase(it);
    awaiting_full_.insert(neighbour);
    throw std::runtime_error("NeighbourMapBuffer: delta " + std::to_string(version) + " of robot " +
                             std::to_string(neighbour) + " " + why + "; waiting for a full map");
  };
  if (decoded.delta && (it == neighbours_.end() || it->second.version + 1 != version))
    drop("without its base version (have " + (it == neighbours_.end() ? "none" : std::to_string(it->second.version)) +
         ")");
  predicted = predicted && decoded.delta;
  // The mean holds the neighbour's message before this one only if that message was of
  // the mean's round (a late one was left out of it).
  if (predicted && !(round_mean_ && round_mean_->round() + 1 == round && it->second.round == round_mean_->round()))
    drop("against the team's mean map of round " + std::to_string(round - 1) + ", which this robot does not hold");
  if (it == neighbours_.end()) {
    Neighbour n;
    n.map = std::make_unique<SemanticOcTree>(options_);
    MapCodec::apply(decoded, *n.map);  // throws before inserting
    it = neighbours_.emplace(neighbour, std::move(n)).first;
  } else if (predicted) {
    // Undecodable payloads threw in decode(); apply() checks the parameters before it
    // writes, so the copy is only replaced by a delta that applies.
    auto map = std::make_unique<SemanticOcTree>(options_);
    round_mean_->writeTo(*map);
    MapCodec::apply(decoded, *map);
    it->second.map = std::move(map);
  } else {
    MapCodec::apply(decoded, *it->second.map);
  }
  if (!decoded.delta) awaiting_full_.erase(neighbour);
  it->second.version = version;
  it->second.round = round;
  it->second.fresh = true;
}

NeighbourMapBuffer::RoundMaps NeighbourMapBuffer::takeRound(int64_t round) {
  RoundMaps taken;
  for (auto& [robot, n] : neighbours_) {
    if (!n.fresh) continue;
    if (n.round == round) taken.maps.push_back({robot, n.map.get()});
    else taken.other_round.emplace_back(robot, n.round);
    n.fresh = false;
  }
  return taken;
}

const SemanticOcTree* NeighbourMapBuffer::map(int neighbour) const {
  const auto it = neighbours_.find(neighbour);
  return it == neighbours_.end() ? nullptr : it->second.map.get();
}

}  // namespace roam
