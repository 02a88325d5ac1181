#ifndef SEMANTIC_OCTOMAP_MAP_CODEC_H
#define SEMANTIC_OCTOMAP_MAP_CODEC_H

// OcTreeKey.h is not self-contained: it needs <cstdint>, <cstddef> and <vector> first.
#include <cstddef>
#include <cstdint>
#include <vector>
#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <vector>

#include "semantic_octomap/node_record.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

struct MapEncodeOptions {
  bool compress = true;
  int zstd_level = 3;
  bool delta = false;  ///< marks the leaves as a partial update
};

/// Bounds on what a decoder accepts (no decompression bombs).
struct MapDecodeLimits {
  size_t max_body_bytes = 256u << 20;
};

/// Versioned binary codec of a semantic map for messages (roam/SemanticOctomap.data).
///
/// All fields little-endian, written one by one:
///   u32 magic "RSOM" | u16 version | u8 flags (bit 0 zstd, bit 1 delta) | u8 0 | u32 body size
///   body (zstd frame when compressed):
///     f64 resolution | u8 tree depth | u8 K_s | u16 K | K x u16 palette ids | u32 leaf count
///     per leaf: u16 key x, y, z | u8 depth | NodeRecord (colour, classes, others)
/// Every leaf carries its occupancy and semantics; inner nodes are rebuilt (Alg. 2)
/// by the receiver.
class MapCodec {
 public:
  static constexpr const char* kName = "roam_semantic_v1";
  static constexpr uint16_t kVersion = 1;

  struct Leaf {
    octomap::OcTreeKey key;
    uint8_t depth;
    NodeRecord data;
  };
  struct Decoded {
    bool compressed = false;
    bool delta = false;
    uint32_t body_size = 0;
    double resolution = 0.0;
    int num_stored_classes = 0;
    std::vector<uint16_t> class_ids;
    std::vector<Leaf> leaves;
  };

  /// All leaves of the tree.
  static std::vector<uint8_t> encode(const SemanticOcTree& tree, const MapEncodeOptions& options);
  /// The body size an encoded payload declares (its size once decompressed);
  /// throws std::runtime_error when the header is missing or malformed.
  static uint32_t declaredBodySize(const std::vector<uint8_t>& payload);
  /// Parses and validates a message payload on its own (sizes, depth, keys aligned
  /// to their depth, leaves not overlapping, class ids in the sender's palette,
  /// finite numbers). Throws std::runtime_error with a description.
  static Decoded decode(const uint8_t* data, size_t size, const MapDecodeLimits& limits);
  static Decoded decode(const std::vector<uint8_t>& data, const MapDecodeLimits& limits = MapDecodeLimits()) {
    return decode(data.data(), data.size(), limits);
  }
  /// Checks the decoded map against `tree` (resolution, palette ids, K_s) and, only
  /// if everything fits, writes it: a full map replaces the tree's content, a delta
  /// overwrites the leaves it carries. Throws std::runtime_error before any change.
  static void apply(const Decoded& map, SemanticOcTree& tree);
};

}  // namespace roam

#endif
