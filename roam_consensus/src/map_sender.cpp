#include "roam_consensus/map_sender.h"

#include <stdexcept>

namespace roam {

MapSender::MapSender(const SemanticOcTreeOptions& map, const MapSenderOptions& options)
    : options_(options), reference_(map) {
  if (options.full_period < 1) throw std::invalid_argument("MapSender: full_period must be at least 1");
  if (!(options.delta.min_change >= 0.0f)) throw std::invalid_argument("MapSender: min_change must not be negative");
}

MapMessage MapSender::encode(const SemanticOcTree& map) {
  MapMessage m;
  m.version = ++version_;
  if ((m.version - 1) % options_.full_period == 0) reference_.clear();
  m.payload = MapCodec::encodeDelta(map, reference_, options_.delta, options_.encode);
  m.delta = MapCodec::isDelta(m.payload);
  return m;
}

}  // namespace roam
