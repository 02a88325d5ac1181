#include "roam_consensus/map_sender.h"

#include <stdexcept>

namespace roam {

MapSender::MapSender(const SemanticOcTreeOptions& map, const MapSenderOptions& options)
    : options_(options), reference_(map) {
  if (options.full_period < 0) throw std::invalid_argument("MapSender: full_period must not be negative");
  if (!(options.delta.min_change >= 0.0f)) throw std::invalid_argument("MapSender: min_change must not be negative");
}

MapMessage MapSender::encode(const SemanticOcTree& map) {
  MapMessage m;
  m.version = ++version_;
  const bool periodic = options_.full_period > 0 && (m.version - 1) % options_.full_period == 0;
  if (full_next_ || m.version == 1 || periodic) reference_.clear();
  full_next_ = false;
  m.payload = MapCodec::encodeDelta(map, reference_, options_.delta, options_.encode);
  m.delta = MapCodec::isDelta(m.payload);
  return m;
}

}  // namespace roam
