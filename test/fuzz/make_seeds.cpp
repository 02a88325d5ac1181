// Writes the seed corpora of the fuzz targets (test/fuzz/<target>/): small valid maps
// as message payloads (full, compressed, delta) and as .ot files. Run by
// `scripts/fuzz --make-seeds`; the seeds are committed.
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/semantic_octree.h"

namespace {

std::unique_ptr<roam::SemanticOcTree> makeTree(int num_classes, int num_stored, double resolution, int hits) {
  roam::SemanticOcTreeOptions options;
  options.resolution = resolution;
  options.num_stored_classes = num_stored;
  std::vector<roam::SemanticClass> classes;
  for (int i = 1; i <= num_classes; ++i) classes.push_back({static_cast<uint16_t>(i), "c" + std::to_string(i), {9, 9, 9}});
  options.palette = roam::ClassPalette(classes);
  auto tree = std::make_unique<roam::SemanticOcTree>(options);
  for (int i = 0; i < hits; ++i) {
    const double x = 0.3 * i, y = 0.1 * (i % 3), z = 0.2 * (i % 2);
    tree->integrateHit(tree->coordToKey(x, y, z), static_cast<uint16_t>(1 + i % num_classes));
    tree->integrateMiss(tree->coordToKey(x, y + 0.5, z));
  }
  return tree;
}

void write(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  const auto small = makeTree(3, 2, 0.2, 6), wide = makeTree(5, 5, 0.1, 20);
  write(dir + "/map_codec/raw.bin", roam::MapCodec::encode(*small, roam::MapEncodeOptions{false, 0, false}));
  write(dir + "/map_codec/zstd.bin", roam::MapCodec::encode(*wide, roam::MapEncodeOptions{true, 3, false}));
  roam::SemanticOcTree reference(small->options());
  reference.integrateHit(reference.coordToKey(0.0, 0.0, 0.0), 1);
  write(dir + "/map_codec/delta.bin",
        roam::MapCodec::encodeDelta(*makeTree(3, 2, 0.2, 9), reference, roam::MapDeltaOptions(),
                                    roam::MapEncodeOptions{false, 0, true}));
  std::ofstream small_file(dir + "/ot_reader/small.ot", std::ios::binary);
  small->write(small_file);
  std::ofstream wide_file(dir + "/ot_reader/wide.ot", std::ios::binary);
  wide->write(wide_file);
  return 0;
}
