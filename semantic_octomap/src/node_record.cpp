#include "semantic_octomap/node_record.h"

#include <cmath>

namespace roam {

void NodeRecord::encode(ByteWriter& w) const {
  w.u8(colour_set ? 1 : 0);
  w.u8(colour.r);
  w.u8(colour.g);
  w.u8(colour.b);
  w.u8(static_cast<uint8_t>(semantics.size()));
  for (const ClassLogOdds& e : semantics) {
    w.u16(e.class_id);
    w.f32(e.log_odds);
  }
  w.f32(semantics.others());
}

NodeRecord NodeRecord::decode(ByteReader& r, const std::string& what) {
  NodeRecord rec;
  const uint8_t flags = r.u8();
  if (flags > 1) throw std::runtime_error(what + ": unknown node flags " + std::to_string(flags));
  rec.colour_set = flags & 1;
  rec.colour.r = r.u8();
  rec.colour.g = r.u8();
  rec.colour.b = r.u8();
  const int n = r.u8();
  if (n > SemanticModel::kMaxStoredClasses)
    throw std::runtime_error(what + ": node stores " + std::to_string(n) + " classes, at most " +
                             std::to_string(SemanticModel::kMaxStoredClasses) + " allowed");
  ClassLogOdds entries[SemanticModel::kMaxStoredClasses];
  for (int i = 0; i < n; ++i) {
    entries[i].class_id = r.u16();
    entries[i].log_odds = r.f32();
    if (entries[i].class_id == kFreeClassId)
      throw std::runtime_error(what + ": stored class id 0 (free) is not a class");
    if (!std::isfinite(entries[i].log_odds))
      throw std::runtime_error(what + ": log-odds of class " + std::to_string(entries[i].class_id) +
                               " is not finite");
    for (int j = 0; j < i; ++j)
      if (entries[j].class_id == entries[i].class_id)
        throw std::runtime_error(what + ": class id " + std::to_string(entries[i].class_id) +
                                 " stored twice in one node");
  }
  const float others = r.f32();
  if (std::isnan(others) || others == std::numeric_limits<float>::infinity())
    throw std::runtime_error(what + ": 'others' log-odds is not a number or +inf");
  rec.semantics.assign(entries, n, others);
  return rec;
}

}  // namespace roam
