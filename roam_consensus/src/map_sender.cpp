#include "roam_consensus/map_sender.h"

#include <stdexcept>

namespace roam {

void MapSenderOptions::validate() const {
  if (full_period < 0) throw std::invalid_argument("MapSender: full_period must not be negative");
  if (!(delta.min_change >= 0.0f)) throw std::invalid_argument("MapSender: min_change must not be negative");
  encode.validate();
  if (encode.log_odds_step > 0.0f && !(encode.log_odds_step <= delta.min_change))
    throw std::invalid_argument("MapSender: a log_odds_step above min_change would re-send every leaf in every delta");
}

MapSender::MapSender(const SemanticOcTreeOptions& map, const MapSenderOptions& options)
    : options_(options), reference_(map) {
  options.validate();
}

MapMessage MapSender::encode(const SemanticOcTree& map, const TeamMeanMap* prediction) {
  MapMessage m;
  m.version = ++version_;
  const bool periodic = options_.full_period > 0 && (m.version - 1) % options_.full_period == 0;
  const bool full = full_next_ || m.version == 1 || periodic;
  if (full) reference_.clear();
  else if (prediction) prediction->writeTo(reference_);
  full_next_ = false;
  m.payload = MapCodec::encodeDelta(map, reference_, options_.delta, options_.encode);
  m.delta = MapCodec::isDelta(m.payload);
  m.predicted = m.delta && prediction != nullptr;
  return m;
}

}  // namespace roam
