// libFuzzer target: a .ot map file (roam/SemanticMapping ~load_map, ~load_on_start).
// SemanticOcTree::read either returns a tree or throws std::runtime_error, without a
// crash or a sanitizer report; a tree it returns encodes for the network. Built and
// run by scripts/fuzz.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/semantic_octree.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream file(std::string(reinterpret_cast<const char*>(data), size), std::ios::binary);
  try {
    const std::unique_ptr<roam::SemanticOcTree> tree = roam::SemanticOcTree::read(file);
    roam::MapCodec::encode(*tree, roam::MapEncodeOptions{false, 0, false});
  } catch (const std::runtime_error&) {
  }
  return 0;
}
