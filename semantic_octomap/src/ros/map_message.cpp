#include "semantic_octomap/ros/map_message.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "semantic_octomap/map_codec.h"

namespace roam {

roam::SemanticOctomap mapMessage(std::vector<uint8_t> payload, const SemanticOcTreeOptions& options,
                                 const std::string& robot_id, uint64_t version) {
  roam::SemanticOctomap msg;
  msg.robot_id = robot_id;
  msg.map_version = version;
  msg.resolution = options.resolution;
  msg.num_stored_classes = static_cast<uint8_t>(options.num_stored_classes);
  msg.codec = MapCodec::kName;
  msg.is_delta = MapCodec::isDelta(payload);
  msg.uncompressed_size = MapCodec::declaredBodySize(payload);
  msg.data = std::move(payload);
  return msg;
}

void checkMapMessage(const roam::SemanticOctomap& msg, const SemanticOcTreeOptions& options) {
  if (msg.codec != MapCodec::kName)
    throw std::runtime_error("a map in codec '" + msg.codec + "', expected '" + MapCodec::kName + "'");
  if (!(std::fabs(msg.resolution - options.resolution) < 1e-9))
    throw std::runtime_error("a map of resolution " + std::to_string(msg.resolution) + " m, expected " +
                             std::to_string(options.resolution) + " m");
  if (msg.num_stored_classes != options.num_stored_classes)
    throw std::runtime_error("a map with K_s = " + std::to_string(msg.num_stored_classes) + ", expected " +
                             std::to_string(options.num_stored_classes));
  const uint32_t declared = MapCodec::declaredBodySize(msg.data);
  if (msg.uncompressed_size != declared)
    throw std::runtime_error("uncompressed_size " + std::to_string(msg.uncompressed_size) +
                             " differs from the payload's declared " + std::to_string(declared) + " bytes");
  if (msg.is_delta != MapCodec::isDelta(msg.data))
    throw std::runtime_error(std::string("is_delta ") + (msg.is_delta ? "true" : "false") +
                             " differs from the payload");
}

}  // namespace roam
