#include "semantic_octomap/semantic_octree_node.h"

#include <cmath>
#include <istream>
#include <ostream>

#include "semantic_octomap/node_record.h"

namespace roam {

void SemanticOcTreeNode::averageColour(Rgb c) {
  if (colour_set_) {
    c.r = static_cast<uint8_t>((static_cast<int>(colour_.r) + c.r) / 2);
    c.g = static_cast<uint8_t>((static_cast<int>(colour_.g) + c.g) / 2);
    c.b = static_cast<uint8_t>((static_cast<int>(colour_.b) + c.b) / 2);
  }
  setColour(c);
}

void SemanticOcTreeNode::copyData(const SemanticOcTreeNode& from) {
  octomap::OcTreeNode::copyData(from);
  colour_ = from.colour_;
  colour_set_ = from.colour_set_;
  semantics_ = from.semantics_;
}

bool SemanticOcTreeNode::operator==(const SemanticOcTreeNode& rhs) const {
  return getValue() == rhs.getValue() && colour_set_ == rhs.colour_set_ && colour_ == rhs.colour_ &&
         semantics_ == rhs.semantics_;
}

std::ostream& SemanticOcTreeNode::writeData(std::ostream& s) const {
  std::vector<uint8_t> buffer;
  ByteWriter w(buffer);
  w.f32(getValue());
  NodeRecord rec;
  rec.colour_set = colour_set_;
  rec.colour = colour_;
  rec.semantics = semantics_;
  rec.encode(w);
  return s.write(reinterpret_cast<const char*>(buffer.data()), buffer.size());
}

std::istream& SemanticOcTreeNode::readData(std::istream& s) {
  // Fixed part: value (4), flags and colour (4), class count (1).
  uint8_t head[9];
  if (!s.read(reinterpret_cast<char*>(head), sizeof(head)))
    throw std::runtime_error("SemanticOcTree .ot: node data truncated");
  const int n = head[8];
  if (n > SemanticModel::kMaxStoredClasses)
    throw std::runtime_error("SemanticOcTree .ot: node stores " + std::to_string(n) + " classes");
  std::vector<uint8_t> buffer(head, head + sizeof(head));
  buffer.resize(sizeof(head) + 6 * n + 4);
  if (!s.read(reinterpret_cast<char*>(buffer.data() + sizeof(head)), buffer.size() - sizeof(head)))
    throw std::runtime_error("SemanticOcTree .ot: node data truncated");
  ByteReader r(buffer.data(), buffer.size(), "SemanticOcTree .ot node");
  const float value = r.f32();
  if (!std::isfinite(value)) throw std::runtime_error("SemanticOcTree .ot: node occupancy is not finite");
  NodeRecord rec = NodeRecord::decode(r, "SemanticOcTree .ot node");
  setLogOdds(value);
  colour_set_ = rec.colour_set;
  colour_ = rec.colour;
  semantics_ = std::move(rec.semantics);
  return s;
}

}  // namespace roam
