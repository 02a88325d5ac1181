// ReusedMapTree: a map loaded after another holds exactly its own leaves (as if decoded
// into a new tree), the tree is kept while resolution and K_s stay, and a map that
// cannot be used leaves it empty and usable.
#include "roam_sim/reused_map_tree.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace roam {
namespace sim {
namespace {

ClassPalette palette() { return ClassPalette({{1, "floor", {}}, {2, "wall", {}}, {3, "chair", {}}}); }

SemanticOcTreeOptions optionsAt(double resolution, int num_stored_classes = 2) {
  SemanticOcTreeOptions options;
  options.resolution = resolution;
  options.num_stored_classes = num_stored_classes;
  options.palette = palette();
  return options;
}

/// A map of an n x n floor patch with a wall along x = 0, plus free space above.
std::vector<uint8_t> encodedMap(double resolution, int n, int num_stored_classes = 2) {
  SemanticOcTree tree(optionsAt(resolution, num_stored_classes));
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      const double cx = (x + 0.5) * resolution, cy = (y + 0.5) * resolution;
      tree.integrateHit(tree.coordToKey(cx, cy, 0.5 * resolution), x == 0 ? 2 : 1);
      tree.integrateMiss(tree.coordToKey(cx, cy, 1.5 * resolution));
    }
  return MapCodec::encode(tree, MapEncodeOptions());
}

/// What a tree holds, as the codec writes it (every leaf, its depth and data).
std::vector<uint8_t> contentOf(const SemanticOcTree& tree) {
  MapEncodeOptions options;
  options.compress = false;
  return MapCodec::encode(tree, options);
}

std::vector<uint8_t> contentOfNewTree(const std::vector<uint8_t>& encoded) {
  const MapCodec::Decoded map = MapCodec::decode(encoded);
  SemanticOcTree tree(optionsAt(map.resolution, map.num_stored_classes));
  MapCodec::apply(map, tree);
  return contentOf(tree);
}

TEST(ReusedMapTree, ASmallerMapAfterABigOneHoldsOnlyItsOwnLeaves) {
  ReusedMapTree reused(palette());
  const std::vector<uint8_t> big = encodedMap(0.1, 40), small = encodedMap(0.1, 5);
  const SemanticOcTree& first = reused.load(MapCodec::decode(big));
  const size_t big_leaves = first.getNumLeafNodes();
  EXPECT_EQ(contentOf(first), contentOfNewTree(big));

  const SemanticOcTree& second = reused.load(MapCodec::decode(small));
  EXPECT_EQ(&second, &first) << "the same resolution and K_s keep the tree";
  EXPECT_LT(second.getNumLeafNodes(), big_leaves);
  EXPECT_EQ(contentOf(second), contentOfNewTree(small));

  EXPECT_EQ(contentOf(reused.load(MapCodec::decode(big))), contentOfNewTree(big));
}

TEST(ReusedMapTree, AnotherResolutionOrKsGetsATreeOfItsOwn) {
  ReusedMapTree reused(palette());
  reused.load(MapCodec::decode(encodedMap(0.1, 10)));
  const std::vector<uint8_t> coarse = encodedMap(0.2, 6);
  const SemanticOcTree& at_coarse = reused.load(MapCodec::decode(coarse));
  EXPECT_DOUBLE_EQ(at_coarse.getResolution(), 0.2);
  EXPECT_EQ(contentOf(at_coarse), contentOfNewTree(coarse));

  const std::vector<uint8_t> one_class = encodedMap(0.2, 6, 1);
  const SemanticOcTree& with_one = reused.load(MapCodec::decode(one_class));
  EXPECT_EQ(with_one.model().num_stored_classes, 1);
  EXPECT_EQ(contentOf(with_one), contentOfNewTree(one_class));
}

TEST(ReusedMapTree, AnUnusableMapLeavesTheTreeEmptyAndTheNextMapLoads) {
  ReusedMapTree reused(ClassPalette({{1, "floor", {}}, {2, "wall", {}}}));  // no chair: another palette
  EXPECT_THROW(reused.load(MapCodec::decode(encodedMap(0.1, 8))), std::runtime_error);

  ReusedMapTree same_palette(palette());
  const std::vector<uint8_t> good = encodedMap(0.1, 8);
  const SemanticOcTree& tree = same_palette.load(MapCodec::decode(good));
  MapCodec::Decoded too_deep = MapCodec::decode(encodedMap(0.1, 3));
  too_deep.leaves.back().depth = 17;  // beyond the tree: fails after the other leaves are in
  EXPECT_THROW(same_palette.load(too_deep), std::invalid_argument);
  EXPECT_EQ(tree.size(), 0u) << "no part of the unusable map stays";
  EXPECT_EQ(contentOf(same_palette.load(MapCodec::decode(good))), contentOfNewTree(good));
}

TEST(ReusedMapTree, RejectsADelta) {
  ReusedMapTree reused(palette());
  MapCodec::Decoded delta = MapCodec::decode(encodedMap(0.1, 4));
  delta.delta = true;
  EXPECT_THROW(reused.load(delta), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
