#include "semantic_octomap/map_codec.h"

#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "semantic_octomap/morton.h"

namespace roam {
namespace {

constexpr uint32_t kMagic = 0x4d4f5352;  // "RSOM"
constexpr size_t kOuterHeaderBytes = 12;
constexpr unsigned kTreeDepth = 16;
constexpr uint64_t kMortonEnd = uint64_t(1) << (3 * kTreeDepth);  // one past the last voxel

/// Depth, gap, colour flag, count and `others` of a leaf without classes.
size_t minLeafBytes(float step) { return 4 + (step > 0.0f ? 2 : 4); }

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

/// One leaf to write, its semantics as the receiver will read them (quantised()).
struct OutLeaf {
  uint64_t start;  ///< Morton code of its cube's first finest voxel
  octomap::OcTreeKey key;
  uint8_t depth;
  bool colour_set;
  Rgb colour;
  SemanticLogOdds semantics;
};

constexpr int16_t kEmptyCode = std::numeric_limits<int16_t>::min();  // "others" = -inf
constexpr int32_t kMaxCode = std::numeric_limits<int16_t>::max();

int16_t quantise(float log_odds, float step) {
  if (log_odds == SemanticLogOdds::kEmpty) return kEmptyCode;
  const double q = std::nearbyint(static_cast<double>(log_odds) / step);
  return static_cast<int16_t>(std::clamp<double>(q, -kMaxCode, kMaxCode));
}

}  // namespace

SemanticLogOdds MapCodec::quantised(const SemanticLogOdds& s, float step) {
  if (step <= 0.0f) return s;
  ClassLogOdds entries[SemanticModel::kMaxStoredClasses];
  int n = 0;
  for (const ClassLogOdds& e : s) entries[n++] = {e.class_id, quantise(e.log_odds, step) * step};
  const int16_t others = quantise(s.others(), step);
  SemanticLogOdds out;
  out.assign(entries, n, others == kEmptyCode ? SemanticLogOdds::kEmpty : others * step);
  return out;
}

namespace {

OutLeaf outLeaf(const octomap::OcTreeKey& key, unsigned depth, const SemanticOcTreeNode& node, float step) {
  return {mortonCode(regionStart(key, depth)), key, static_cast<uint8_t>(depth), node.isColourSet(), node.colour(),
          MapCodec::quantised(node.semantics(), step)};
}

void writeVarint(ByteWriter& w, uint64_t v) {
  while (v >= 0x80) {
    w.u8(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  w.u8(static_cast<uint8_t>(v));
}

uint64_t readVarint(ByteReader& r) {
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const uint8_t b = r.u8();
    v |= static_cast<uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) return v;
  }
  fail("a varint is longer than 10 bytes");
}

float readLogOdds(ByteReader& r, float step) {
  if (step <= 0.0f) return r.f32();
  const int16_t q = static_cast<int16_t>(r.u16());
  return q == kEmptyCode ? SemanticLogOdds::kEmpty : q * step;
}

void writeLogOdds(ByteWriter& w, float log_odds, float step) {
  if (step > 0.0f)
    w.u16(static_cast<uint16_t>(quantise(log_odds, step)));
  else
    w.f32(log_odds);
}

/// The body (MapCodec's layout) of `leaves`, sorted here by Morton code.
std::vector<uint8_t> writeBody(const SemanticOcTree& tree, std::vector<OutLeaf>& leaves, float step) {
  std::sort(leaves.begin(), leaves.end(), [](const OutLeaf& a, const OutLeaf& b) { return a.start < b.start; });
  std::vector<uint8_t> body;
  ByteWriter w(body);
  w.f64(tree.getResolution());
  w.u8(static_cast<uint8_t>(tree.getTreeDepth()));
  w.u8(static_cast<uint8_t>(tree.model().num_stored_classes));
  w.u16(static_cast<uint16_t>(tree.palette().size()));
  for (const SemanticClass& c : tree.palette().classes()) w.u16(c.id);
  w.f32(step);
  w.u32(static_cast<uint32_t>(leaves.size()));
  for (const OutLeaf& l : leaves) w.u8(l.depth);
  uint64_t end = 0;
  for (const OutLeaf& l : leaves) {
    writeVarint(w, l.start - end);
    end = l.start + (uint64_t(1) << (3 * (kTreeDepth - l.depth)));
  }
  for (const OutLeaf& l : leaves) w.u8(l.colour_set ? 1 : 0);
  for (const OutLeaf& l : leaves)
    if (l.colour_set) {
      w.u8(l.colour.r);
      w.u8(l.colour.g);
      w.u8(l.colour.b);
    }
  for (const OutLeaf& l : leaves) w.u8(static_cast<uint8_t>(l.semantics.size()));
  for (const OutLeaf& l : leaves)
    for (const ClassLogOdds& e : l.semantics) w.u16(e.class_id);
  for (const OutLeaf& l : leaves)
    for (const ClassLogOdds& e : l.semantics) writeLogOdds(w, e.log_odds, step);
  for (const OutLeaf& l : leaves) writeLogOdds(w, l.semantics.others(), step);
  return body;
}

/// Prepends the outer header and compresses.
std::vector<uint8_t> seal(const std::vector<uint8_t>& body, bool delta, const MapEncodeOptions& options) {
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

void MapEncodeOptions::validate() const {
  if (!(log_odds_step >= 0.0f && log_odds_step <= 1.0f))
    throw std::invalid_argument("MapEncodeOptions: log_odds_step must be in [0, 1]");
}

std::vector<uint8_t> MapCodec::encode(const SemanticOcTree& tree, const MapEncodeOptions& options) {
  options.validate();
  std::vector<OutLeaf> leaves;
  leaves.reserve(tree.getNumLeafNodes());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    leaves.push_back(outLeaf(it.getKey(), it.getDepth(), *it, options.log_odds_step));
  return seal(writeBody(tree, leaves, options.log_odds_step), options.delta, options);
}

std::vector<uint8_t> MapCodec::encodeDelta(const SemanticOcTree& current, SemanticOcTree& reference,
                                           const MapDeltaOptions& delta, const MapEncodeOptions& options) {
  options.validate();
  if (!sameParameters(current, reference))
    throw std::invalid_argument("MapCodec::encodeDelta: the reference map has another resolution, K_s or palette");
  DeltaCollector collector(current, reference, delta.min_change);
  const bool full = reference.getRoot() == nullptr || collector.needs_full;
  if (full) {
    collector.changed.clear();
    for (auto it = current.begin_leafs(), end = current.end_leafs(); it != end; ++it)
      collector.changed.push_back({it.getKey(), static_cast<unsigned>(it.getDepth()), &*it});
  }
  std::vector<OutLeaf> leaves;
  leaves.reserve(collector.changed.size());
  for (const DeltaCollector::Changed& c : collector.changed)
    leaves.push_back(outLeaf(c.key, c.depth, *c.node, options.log_odds_step));
  const std::vector<uint8_t> body = writeBody(current, leaves, options.log_odds_step);
  // The receiver's side, exactly as apply() will do it there.
  if (full) reference.clear();
  for (const OutLeaf& l : leaves) reference.setLeaf(l.key, l.depth, l.semantics, l.colour_set, l.colour);
  reference.updateInnerOccupancy();
  return seal(body, !full, options);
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

  const float step = r.f32();
  if (!(step >= 0.0f && step <= 1.0f)) fail("log-odds step is not in [0, 1]");
  map.log_odds_step = step;
  const uint32_t leaf_count = r.u32();
  if (static_cast<uint64_t>(leaf_count) * minLeafBytes(step) > r.remaining())
    fail("declares " + std::to_string(leaf_count) + " leaves, more than the payload can hold");
  map.leaves.resize(leaf_count);
  for (Leaf& leaf : map.leaves) {
    leaf.depth = r.u8();
    if (leaf.depth > kTreeDepth) fail("leaf depth " + std::to_string(leaf.depth) + " beyond 16");
  }
  // Cubes in Morton order, each starting at or after the end of the one before: sorted
  // and never overlapping by construction.
  uint64_t end = 0;
  for (Leaf& leaf : map.leaves) {
    const uint64_t gap = readVarint(r), size = uint64_t(1) << (3 * (kTreeDepth - leaf.depth));
    if (gap > kMortonEnd - end || size > kMortonEnd - (end + gap)) fail("a leaf lies outside the tree");
    const uint64_t start = end + gap;
    if (start % size != 0) fail("leaf key is not aligned to its depth " + std::to_string(leaf.depth));
    end = start + size;
    const octomap::key_type half = leaf.depth < kTreeDepth ? 1u << (kTreeDepth - leaf.depth - 1) : 0;
    for (int i = 0; i < 3; ++i) leaf.key.k[i] = static_cast<octomap::key_type>(compactBits3(start >> i) + half);
  }
  for (Leaf& leaf : map.leaves) {
    const uint8_t flags = r.u8();
    if (flags > 1) fail("unknown node flags " + std::to_string(flags));
    leaf.data.colour_set = flags & 1;
  }
  for (Leaf& leaf : map.leaves)
    if (leaf.data.colour_set) leaf.data.colour = {r.u8(), r.u8(), r.u8()};
  std::vector<uint8_t> counts(leaf_count);
  size_t entries = 0;
  for (uint8_t& n : counts) {
    n = r.u8();
    if (n > map.num_stored_classes) fail("a leaf stores more classes than K_s");
    entries += n;
  }
  std::vector<ClassLogOdds> stored(entries);
  for (ClassLogOdds& e : stored) {
    e.class_id = r.u16();
    if (!std::binary_search(sorted_ids.begin(), sorted_ids.end(), e.class_id))
      fail("a leaf stores class id " + std::to_string(e.class_id) + " which is not in the palette");
  }
  for (ClassLogOdds& e : stored) {
    e.log_odds = readLogOdds(r, step);
    if (!std::isfinite(e.log_odds)) fail("log-odds of class " + std::to_string(e.class_id) + " is not finite");
  }
  size_t next = 0;
  for (uint32_t i = 0; i < leaf_count; ++i) {
    const ClassLogOdds* first = stored.data() + next;
    const int n = counts[i];
    next += n;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < a; ++b)
        if (first[a].class_id == first[b].class_id)
          fail("class id " + std::to_string(first[a].class_id) + " stored twice in one leaf");
    const float others = readLogOdds(r, step);
    if (std::isnan(others) || others == std::numeric_limits<float>::infinity())
      fail("'others' log-odds is not a number or +inf");
    if ((n == num_classes) != (others == SemanticLogOdds::kEmpty))
      fail("a leaf's 'others' must be -inf exactly when it stores every class");
    map.leaves[i].data.semantics.assign(first, n, others);
  }
  if (r.remaining() != 0) fail(std::to_string(r.remaining()) + " unexpected bytes after the last leaf");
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
