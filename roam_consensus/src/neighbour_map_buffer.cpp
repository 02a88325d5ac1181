#include "roam_consensus/neighbour_map_buffer.h"

#include <stdexcept>
#include <string>

namespace roam {

NeighbourMapBuffer::NeighbourMapBuffer(const SemanticOcTreeOptions& map, const MapDecodeLimits& limits)
    : options_(map), limits_(limits) {
  map.validate();
}

void NeighbourMapBuffer::receive(int neighbour, uint64_t version, const uint8_t* data, size_t size) {
  const MapCodec::Decoded decoded = MapCodec::decode(data, size, limits_);
  auto it = neighbours_.find(neighbour);
  if (decoded.delta && (it == neighbours_.end() || it->second.version + 1 != version)) {
    const std::string known = it == neighbours_.end() ? "none" : std::to_string(it->second.version);
    if (it != neighbours_.end()) neighbours_.erase(it);
    throw std::runtime_error("NeighbourMapBuffer: delta " + std::to_string(version) + " of robot " +
                             std::to_string(neighbour) + " without its base version (have " + known +
                             "); waiting for a full map");
  }
  if (it == neighbours_.end()) {
    Neighbour n;
    n.map = std::make_unique<SemanticOcTree>(options_);
    MapCodec::apply(decoded, *n.map);  // throws before inserting
    it = neighbours_.emplace(neighbour, std::move(n)).first;
  } else {
    MapCodec::apply(decoded, *it->second.map);
  }
  it->second.version = version;
  it->second.fresh = true;
}

std::vector<NeighbourMap> NeighbourMapBuffer::takeFresh() {
  std::vector<NeighbourMap> fresh;
  for (auto& [robot, n] : neighbours_)
    if (n.fresh) {
      fresh.push_back({robot, n.map.get()});
      n.fresh = false;
    }
  return fresh;
}

const SemanticOcTree* NeighbourMapBuffer::map(int neighbour) const {
  const auto it = neighbours_.find(neighbour);
  return it == neighbours_.end() ? nullptr : it->second.map.get();
}

}  // namespace roam
