#include "semantic_octomap/map_codec.h"

#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "semantic_octomap/morton.h"

namespace roam {
namespace {

constexpr uint32_t kMagic = 0x4d4f5352;  // "RSOM"
constexpr size_t kOuterHeaderBytes = 12;
constexpr size_t kMinLeafBytes = 7 + 5 + 4;  // key + depth, colour + count, others
constexpr unsigned kTreeDepth = 16;

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error("MapCodec: " + message); }

/// First key of the region a node at `depth` covers, or fail when `key` is not the
/// node key OctoMap uses at that depth (OcTreeBaseImpl::adjustKeyAtDepth).
octomap::OcTreeKey regionStart(const octomap::OcTreeKey& key, unsigned depth) {
  const unsigned diff = kTreeDepth - depth;
  if (diff == 0) return key;
  octomap::OcTreeKey start;
  for (int i = 0; i < 3; ++i) {
    const unsigned mask = (1u << diff) - 1;
    if ((key.k[i] & mask) != (1u << (diff - 1))) fail("leaf key is not aligned to its depth " + std::to_string(depth));
    start.k[i] = static_cast<octomap::key_type>(key.k[i] & ~mask);
  }
  return start;
}

}  // namespace

namespace {

/// The body up to and including a zero leaf count; returns the count's offset.
size_t beginBody(const SemanticOcTree& tree, std::vector<uint8_t>& body) {
  ByteWriter w(body);
  w.f64(tree.getResolution());
  w.u8(static_cast<uint8_t>(tree.getTreeDepth()));
  w.u8(static_cast<uint8_t>(tree.model().num_stored_classes));
  w.u16(static_cast<uint16_t>(tree.palette().size()));
  for (const SemanticClass& c : tree.palette().classes()) w.u16(c.id);
  const size_t count_offset = body.size();
  w.u32(0);
  return count_offset;
}

void writeLeaf(ByteWriter& w, const octomap::OcTreeKey& key, unsigned depth, const SemanticOcTreeNode& node,
               NodeRecord& scratch) {
  w.u16(key.k[0]);
  w.u16(key.k[1]);
  w.u16(key.k[2]);
  w.u8(static_cast<uint8_t>(depth));
  scratch.colour_set = node.isColourSet();
  scratch.colour = node.colour();
  scratch.semantics = node.semantics();
  scratch.encode(w);
}

/// Fills in the leaf count, prepends the outer header and compresses.
std::vector<uint8_t> seal(std::vector<uint8_t>& body, size_t count_offset, uint32_t leaves, bool delta,
                          const MapEncodeOptions& options) {
  for (int i = 0; i < 4; ++i) body[count_offset + i] = static_cast<uint8_t>(leaves >> (8 * i));
  std::vector<uint8_t> out;
  ByteWriter header(out);
  header.u32(kMagic);
  header.u16(MapCodec::kVersion);
  header.u8((options.compress ? 1 : 0) | (delta ? 2 : 0));
  header.u8(0);
  header.u32(static_cast<uint32_t>(body.size()));
  if (!options.compress) {
    out.insert(out.end(), body.begin(), body.end());
    return out;
  }
  out.resize(kOuterHeaderBytes + ZSTD_compressBound(body.size()));
  const size_t n = ZSTD_compress(out.data() + kOuterHeaderBytes, out.size() - kOuterHeaderBytes, body.data(),
                                 body.size(), options.zstd_level);
  if (ZSTD_isError(n)) fail(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(kOuterHeaderBytes + n);
  return out;
}

/// The key OctoMap gives child `pos` of the node at `key`, one level below `depth`
/// (as its leaf iterator computes them).
octomap::OcTreeKey childKey(const octomap::OcTreeKey& key, unsigned depth, unsigned pos) {
  octomap::OcTreeKey child;
  octomap::computeChildKey(pos, static_cast<octomap::key_type>((1u << (kTreeDepth - 1)) >> (depth + 1)), key, child);
  return child;
}

/// The leaves of `current` a receiver holding `reference` lacks or holds differently
/// (MapCodec::encodeDelta), found by descending both trees together.
class DeltaCollector {
 public:
  struct Changed {
    octomap::OcTreeKey key;
    unsigned depth;
    const SemanticOcTreeNode* node;
  };

  DeltaCollector(const SemanticOcTree& current, const SemanticOcTree& reference, float min_change)
      : current_(current), reference_(reference), min_change_(min_change) {
    const octomap::key_type centre = 1u << (kTreeDepth - 1);
    visit(current.getRoot(), reference.getRoot(), octomap::OcTreeKey(centre, centre, centre), 0);
  }

  std::vector<Changed> changed;
  /// `reference` knows a region `current` does not: only a full map can say so.
  bool needs_full = false;

 private:
  bool differs(const SemanticOcTreeNode& c, const SemanticOcTreeNode& r) const {
    if (min_change_ <= 0.0f) return !(c == r);
    return maxLogOddsDifference(c.semantics(), r.semantics(), current_.model().num_classes) > min_change_;
  }

  void emitAll(const SemanticOcTreeNode* c, const octomap::OcTreeKey& key, unsigned depth) {
    if (!current_.nodeHasChildren(c)) {
      changed.push_back({key, depth, c});
      return;
    }
    for (unsigned i = 0; i < 8; ++i)
      if (current_.nodeChildExists(c, i)) emitAll(current_.getNodeChild(c, i), childKey(key, depth, i), depth + 1);
  }

  /// Whether the receiver's subtree `r` covers the leaf `c`'s whole cube with values
  /// `c` does not differ from.
  bool covers(const SemanticOcTreeNode& c, const SemanticOcTreeNode* r) const {
    if (!reference_.nodeHasChildren(r)) return !differs(c, *r);
    for (unsigned i = 0; i < 8; ++i)
      if (!reference_.nodeChildExists(r, i) || !covers(c, reference_.getNodeChild(r, i))) return false;
    return true;
  }

  /// `c`'s cube lies inside the receiver's leaf `r`.
  void visitInside(const SemanticOcTreeNode* c, const SemanticOcTreeNode& r, const octomap::OcTreeKey& key,
                   unsigned depth) {
    if (!current_.nodeHasChildren(c)) {
      if (differs(*c, r)) changed.push_back({key, depth, c});
      return;
    }
    for (unsigned i = 0; i < 8 && !needs_full; ++i) {
      if (!current_.nodeChildExists(c, i)) {
        needs_full = true;
        return;
      }
      visitInside(current_.getNodeChild(c, i), r, childKey(key, depth, i), depth + 1);
    }
  }

  void visit(const SemanticOcTreeNode* c, const SemanticOcTreeNode* r, const octomap::OcTreeKey& key,
             unsigned depth) {
    if (needs_full) return;
    if (c == nullptr) {
      needs_full = r != nullptr;
      return;
    }
    if (r == nullptr) {
      emitAll(c, key, depth);
      return;
    }
    if (!current_.nodeHasChildren(c)) {
      if (!covers(*c, r)) changed.push_back({key, depth, c});
      return;
    }
    if (!reference_.nodeHasChildren(r)) {
      visitInside(c, *r, key, depth);
      return;
    }
    for (unsigned i = 0; i < 8; ++i)
      visit(current_.nodeChildExists(c, i) ? current_.getNodeChild(c, i) : nullptr,
            reference_.nodeChildExists(r, i) ? reference_.getNodeChild(r, i) : nullptr, childKey(key, depth, i),
            depth + 1);
  }

  const SemanticOcTree& current_;
  const SemanticOcTree& reference_;
  float min_change_;
};

bool sameParameters(const SemanticOcTree& a, const SemanticOcTree& b) {
  return a.getResolution() == b.getResolution() && a.model().num_stored_classes == b.model().num_stored_classes &&
         a.palette().sameIds(b.palette());
}

}  // namespace

std::vector<uint8_t> MapCodec::encode(const SemanticOcTree& tree, const MapEncodeOptions& options) {
  std::vector<uint8_t> body;
  const size_t count_offset = beginBody(tree, body);
  ByteWriter w(body);
  uint32_t leaves = 0;
  NodeRecord scratch;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it, ++leaves)
    writeLeaf(w, it.getKey(), it.getDepth(), *it, scratch);
  return seal(body, count_offset, leaves, options.delta, options);
}

std::vector<uint8_t> MapCodec::encodeDelta(const SemanticOcTree& current, SemanticOcTree& reference,
                                           const MapDeltaOptions& delta, const MapEncodeOptions& options) {
  if (!sameParameters(current, reference))
    throw std::invalid_argument("MapCodec::encodeDelta: the reference map has another resolution, K_s or palette");
  DeltaCollector collector(current, reference, delta.min_change);
  const bool full = reference.getRoot() == nullptr || collector.needs_full;
  if (full) {
    collector.changed.clear();
    for (auto it = current.begin_leafs(), end = current.end_leafs(); it != end; ++it)
      collector.changed.push_back({it.getKey(), static_cast<unsigned>(it.getDepth()), &*it});
  }
  std::vector<uint8_t> body;
  const size_t count_offset = beginBody(current, body);
  ByteWriter w(body);
  NodeRecord scratch;
  for (const DeltaCollector::Changed& c : collector.changed) writeLeaf(w, c.key, c.depth, *c.node, scratch);
  // The receiver's side, exactly as apply() will do it there.
  if (full) reference.clear();
  for (const DeltaCollector::Changed& c : collector.changed)
    reference.setLeaf(c.key, c.depth, c.node->semantics(), c.node->isColourSet(), c.node->colour());
  reference.updateInnerOccupancy();
  return seal(body, count_offset, static_cast<uint32_t>(collector.changed.size()), !full, options);
}

namespace {

struct OuterHeader {
  bool compressed, delta;
  uint32_t body_size;
};

OuterHeader readOuterHeader(const uint8_t* data, size_t size) {
  ByteReader outer(data, size, "MapCodec header");
  if (outer.u32() != kMagic) fail("not a ROAM semantic map payload (bad magic)");
  const uint16_t version = outer.u16();
  if (version != MapCodec::kVersion) fail("unsupported codec version " + std::to_string(version));
  const uint8_t flags = outer.u8();
  if (flags & ~3u) fail("unknown flags " + std::to_string(flags));
  outer.u8();
  return {(flags & 1) != 0, (flags & 2) != 0, outer.u32()};
}

}  // namespace

uint32_t MapCodec::declaredBodySize(const std::vector<uint8_t>& payload) {
  return readOuterHeader(payload.data(), payload.size()).body_size;
}

bool MapCodec::isDelta(const std::vector<uint8_t>& payload) {
  return readOuterHeader(payload.data(), payload.size()).delta;
}

MapCodec::Decoded MapCodec::decode(const uint8_t* data, size_t size, const MapDecodeLimits& limits) {
  Decoded map;
  const OuterHeader header = readOuterHeader(data, size);
  map.compressed = header.compressed;
  map.delta = header.delta;
  map.body_size = header.body_size;
  if (map.body_size > limits.max_body_bytes)
    fail("declared body of " + std::to_string(map.body_size) + " bytes exceeds the limit of " +
         std::to_string(limits.max_body_bytes));

  std::vector<uint8_t> inflated;
  const uint8_t* body = data + kOuterHeaderBytes;
  size_t body_size = size - kOuterHeaderBytes;
  if (map.compressed) {
    const unsigned long long content = ZSTD_getFrameContentSize(body, body_size);
    if (content == ZSTD_CONTENTSIZE_ERROR || content == ZSTD_CONTENTSIZE_UNKNOWN)
      fail("compressed body is not a zstd frame with a known size");
    if (content != map.body_size)
      fail("zstd frame holds " + std::to_string(content) + " bytes, header declares " + std::to_string(map.body_size));
    inflated.resize(map.body_size);
    const size_t n = ZSTD_decompress(inflated.data(), inflated.size(), body, body_size);
    if (ZSTD_isError(n)) fail(std::string("zstd decompression failed: ") + ZSTD_getErrorName(n));
    if (n != map.body_size) fail("decompressed size differs from the declared size");
    body = inflated.data();
    body_size = inflated.size();
  } else if (body_size != map.body_size) {
    fail("body holds " + std::to_string(body_size) + " bytes, header declares " + std::to_string(map.body_size));
  }

  ByteReader r(body, body_size, "MapCodec body");
  map.resolution = r.f64();
  if (!std::isfinite(map.resolution) || !(map.resolution > 0.0)) fail("resolution is not a positive number");
  const unsigned depth = r.u8();
  if (depth != kTreeDepth) fail("tree depth " + std::to_string(depth) + " (only 16 is supported)");
  map.num_stored_classes = r.u8();
  if (map.num_stored_classes < 1 || map.num_stored_classes > SemanticModel::kMaxStoredClasses)
    fail("K_s = " + std::to_string(map.num_stored_classes) + " outside 1..8");
  const int num_classes = r.u16();
  if (num_classes < 1) fail("empty class palette");
  map.class_ids.resize(num_classes);
  for (uint16_t& id : map.class_ids) id = r.u16();
  std::vector<uint16_t> sorted_ids = map.class_ids;
  std::sort(sorted_ids.begin(), sorted_ids.end());
  if (sorted_ids.front() == kFreeClassId) fail("palette contains class id 0");
  if (std::adjacent_find(sorted_ids.begin(), sorted_ids.end()) != sorted_ids.end()) fail("palette repeats a class id");

  const uint32_t leaf_count = r.u32();
  if (static_cast<uint64_t>(leaf_count) * kMinLeafBytes > r.remaining())
    fail("declares " + std::to_string(leaf_count) + " leaves, more than the payload can hold");
  map.leaves.reserve(leaf_count);
  std::vector<std::pair<uint64_t, uint64_t>> regions;
  regions.reserve(leaf_count);
  for (uint32_t i = 0; i < leaf_count; ++i) {
    Leaf leaf;
    leaf.key.k[0] = r.u16();
    leaf.key.k[1] = r.u16();
    leaf.key.k[2] = r.u16();
    leaf.depth = r.u8();
    if (leaf.depth > kTreeDepth) fail("leaf depth " + std::to_string(leaf.depth) + " beyond 16");
    const uint64_t start = mortonCode(regionStart(leaf.key, leaf.depth));
    regions.emplace_back(start, start + (uint64_t(1) << (3 * (kTreeDepth - leaf.depth))));
    leaf.data = NodeRecord::decode(r, "MapCodec leaf");
    const SemanticLogOdds& s = leaf.data.semantics;
    if (s.size() > map.num_stored_classes) fail("a leaf stores more classes than K_s");
    for (const ClassLogOdds& e : s)
      if (!std::binary_search(sorted_ids.begin(), sorted_ids.end(), e.class_id))
        fail("a leaf stores class id " + std::to_string(e.class_id) + " which is not in the palette");
    if ((s.size() == num_classes) != (s.others() == SemanticLogOdds::kEmpty))
      fail("a leaf's 'others' must be -inf exactly when it stores every class");
    map.leaves.push_back(std::move(leaf));
  }
  if (r.remaining() != 0) fail(std::to_string(r.remaining()) + " unexpected bytes after the last leaf");
  std::sort(regions.begin(), regions.end());
  for (size_t i = 1; i < regions.size(); ++i)
    if (regions[i].first < regions[i - 1].second) fail("two leaves overlap");
  return map;
}

void MapCodec::apply(const Decoded& map, SemanticOcTree& tree) {
  if (map.resolution != tree.getResolution())
    fail("map resolution " + std::to_string(map.resolution) + " m differs from this map's " +
         std::to_string(tree.getResolution()) + " m");
  if (map.num_stored_classes != tree.model().num_stored_classes)
    fail("map keeps K_s = " + std::to_string(map.num_stored_classes) + ", this map " +
         std::to_string(tree.model().num_stored_classes));
  const auto& classes = tree.palette().classes();
  bool same = classes.size() == map.class_ids.size();
  for (size_t i = 0; same && i < classes.size(); ++i) same = classes[i].id == map.class_ids[i];
  if (!same) fail("the map's class palette differs from this map's palette");

  if (!map.delta) tree.clear();
  for (const Leaf& leaf : map.leaves)
    tree.setLeaf(leaf.key, leaf.depth, leaf.data.semantics, leaf.data.colour_set, leaf.data.colour);
  tree.updateInnerOccupancy();
}

}  // namespace roam
