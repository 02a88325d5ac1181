#ifndef SEMANTIC_OCTOMAP_MAP_CODEC_H
#define SEMANTIC_OCTOMAP_MAP_CODEC_H

// OcTreeKey.h is not self-contained: it needs <cstdint>, <cstddef> and <vector> first.
#include <cstddef>
#include <cstdint>
#include <vector>
#include <octomap/OcTreeKey.h>

#include "semantic_octomap/node_record.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

struct MapEncodeOptions {
  bool compress = true;
  int zstd_level = 3;
  bool delta = false;  ///< marks the leaves as a partial update
  /// 0: log-odds as f32, exactly. Otherwise each is sent as the nearest multiple of this
  /// step (an i16 count, up to +-32767 steps; MapSender uses 1/128, an error of at most
  /// 0.004): a float's low mantissa bits are noise to zstd, so a leaf costs about half.
  float log_odds_step = 0.0f;
  /// Throws std::invalid_argument unless 0 <= log_odds_step <= 1.
  void validate() const;
};

/// Which leaves a delta carries (MapCodec::encodeDelta).
struct MapDeltaOptions {
  /// A leaf is re-sent when one of its class log-odds moved by more than this since the
  /// receiver's copy (maxLogOddsDifference); smaller changes wait until they add up to
  /// more. 0 re-sends every leaf that differs in any way, colour included, so the
  /// receiver's map equals the sender's.
  float min_change = 0.0f;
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
///     f64 resolution | u8 tree depth | u8 K_s | u16 K | K x u16 palette ids |
///     f32 log-odds step s (0: values are f32) | u32 leaf count N |
///     then column by column, the leaves in Morton order of their cubes:
///     N x u8 depth | N x varint gap (a cube's first voxel's Morton code minus the end
///     of the cube before; sorted and never overlapping by construction) |
///     N x u8 colour flag | 3 x u8 rgb per leaf with the flag |
///     N x u8 n (stored classes) | sum n x u16 class id | sum n x value (log-odds) |
///     N x value (others)
///   value: f32 when s = 0, else i16 q for q s (others: -32768 for -inf).
/// Every leaf carries its occupancy and semantics; inner nodes are rebuilt (Alg. 2)
/// by the receiver. Columns, not records: like values lie together, and zstd takes a
/// team run's deltas to 6.2 bytes a leaf (s = 1/128; README, consensus) against 10.5 for
/// v1's records of f32 values.
class MapCodec {
 public:
  static constexpr const char* kName = "roam_semantic_v2";
  static constexpr uint16_t kVersion = 2;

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
    float log_odds_step = 0.0f;  ///< MapEncodeOptions::log_odds_step of the sender
    std::vector<uint16_t> class_ids;
    std::vector<Leaf> leaves;
  };

  /// All leaves of the tree. Throws std::invalid_argument for bad options.
  static std::vector<uint8_t> encode(const SemanticOcTree& tree, const MapEncodeOptions& options);
  /// The leaves of `current` that a receiver holding `reference` lacks or holds off by
  /// more than delta.min_change, as a delta payload (options.delta is ignored), and
  /// `reference` updated to what the receiver holds after applying it, so a sender keeps
  /// one reference per receiver (or per broadcast) and encodes the next delta against
  /// it. An empty `reference` (nothing sent yet) gives the full map, as does a
  /// `current` without a region `reference` knows (a delta cannot remove leaves: after
  /// clear() or a load). Maps must share resolution, K_s and palette
  /// (std::invalid_argument).
  static std::vector<uint8_t> encodeDelta(const SemanticOcTree& current, SemanticOcTree& reference,
                                          const MapDeltaOptions& delta, const MapEncodeOptions& options);
  /// The body size an encoded payload declares (its size once decompressed);
  /// throws std::runtime_error when the header is missing or malformed.
  static uint32_t declaredBodySize(const std::vector<uint8_t>& payload);
  /// Whether a payload is a delta (header flag); throws like declaredBodySize().
  static bool isDelta(const std::vector<uint8_t>& payload);
  /// Parses and validates a message payload on its own (sizes, depth, keys aligned
  /// to their depth, leaves not overlapping, class ids in the sender's palette,
  /// finite numbers). Throws std::runtime_error with a description.
  static Decoded decode(const uint8_t* data, size_t size, const MapDecodeLimits& limits);
  static Decoded decode(const std::vector<uint8_t>& data, const MapDecodeLimits& limits = MapDecodeLimits()) {
    return decode(data.data(), data.size(), limits);
  }
  /// `s` as a receiver decodes it from a payload of log_odds_step `step` (0: s itself).
  static SemanticLogOdds quantised(const SemanticLogOdds& s, float step);
  /// Checks the decoded map against `tree` (resolution, palette ids, K_s) and, only
  /// if everything fits, writes it: a full map replaces the tree's content, a delta
  /// overwrites the leaves it carries. Throws std::runtime_error before any change.
  static void apply(const Decoded& map, SemanticOcTree& tree);
};

}  // namespace roam

#endif
