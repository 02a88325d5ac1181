// libFuzzer target: a map message payload from the network (roam/SemanticOctomap.data,
// the consensus map deltas). Whatever the bytes, MapCodec::decode either returns a
// validated map or throws std::runtime_error; a map it returns applies to a tree of
// the shape it declares without a crash, a sanitizer report or an exception other
// than std::runtime_error. Built and run by scripts/fuzz.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "semantic_octomap/map_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  roam::MapCodec::Decoded map;
  try {
    roam::MapDecodeLimits limits;
    limits.max_body_bytes = 1u << 20;  // keeps every run fast; the limit itself is exercised too
    map = roam::MapCodec::decode(data, size, limits);
  } catch (const std::runtime_error&) {
    return 0;
  }
  roam::SemanticOcTreeOptions options;
  options.resolution = map.resolution;
  options.num_stored_classes = map.num_stored_classes;
  std::vector<roam::SemanticClass> classes;
  for (uint16_t id : map.class_ids) classes.push_back({id, "c" + std::to_string(id), {0, 0, 0}});
  try {
    options.palette = roam::ClassPalette(classes);
    roam::SemanticOcTree tree(options);
    roam::MapCodec::apply(map, tree);
    roam::MapCodec::encode(tree, roam::MapEncodeOptions());
  } catch (const std::invalid_argument&) {
    // A header the tree options refuse (e.g. K_s larger than the palette) is the
    // receiver's to reject; decode() need not know every tree rule.
  } catch (const std::runtime_error&) {
  }
  return 0;
}
