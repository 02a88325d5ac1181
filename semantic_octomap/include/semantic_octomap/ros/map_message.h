#ifndef SEMANTIC_OCTOMAP_ROS_MAP_MESSAGE_H
#define SEMANTIC_OCTOMAP_ROS_MAP_MESSAGE_H

#include <roam/SemanticOctomap.h>

#include <cstdint>
#include <string>
#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// A MapCodec payload of a map built with `options` as roam/SemanticOctomap: codec,
/// resolution and K_s from `options`, is_delta and uncompressed_size from the payload's
/// own header. The header is left to the caller.
roam::SemanticOctomap mapMessage(std::vector<uint8_t> payload, const SemanticOcTreeOptions& options,
                                 const std::string& robot_id, uint64_t version);

/// Throws std::runtime_error when `msg` cannot be applied to a map built with `options`:
/// another codec, resolution or K_s, or message fields that contradict the payload's
/// header (is_delta, uncompressed_size: a sender that lies about the size it will
/// decompress to is not trusted with the rest).
void checkMapMessage(const roam::SemanticOctomap& msg, const SemanticOcTreeOptions& options);

}  // namespace roam

#endif
