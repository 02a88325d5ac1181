#ifndef SEMANTIC_OCTOMAP_NODE_RECORD_H
#define SEMANTIC_OCTOMAP_NODE_RECORD_H

#include "semantic_octomap/byte_io.h"
#include "semantic_octomap/class_palette.h"
#include "semantic_octomap/semantic_log_odds.h"

namespace roam {

/// The serialised data of one node, shared by the .ot format and the wire codec:
///   u8 flags (bit 0: colour set) | u8 r g b | u8 n | n x (u16 class id, f32 log-odds) | f32 others
struct NodeRecord {
  bool colour_set = false;
  Rgb colour;
  SemanticLogOdds semantics;

  void encode(ByteWriter& w) const;
  /// Validates what a reader can check alone (class count, finite numbers, repeated
  /// ids); throws std::runtime_error with `what` in the message.
  static NodeRecord decode(ByteReader& r, const std::string& what);
};

}  // namespace roam

#endif
