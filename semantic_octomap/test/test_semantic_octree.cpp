// SemanticOcTree: structure (prune / expand), Alg. 2 in inner nodes, .ot files.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <random>
#include <sstream>

#include "semantic_octomap/map_statistics.h"
#include "semantic_octomap/morton.h"
#include "test_helpers.h"

namespace roam {
namespace {

using octomap::OcTreeKey;

std::vector<OcTreeKey> childrenOfOneParent(const octomap::OcTree& t) {
  const OcTreeKey base = t.coordToKey(1.05, 2.05, 0.35);
  std::vector<OcTreeKey> keys;
  for (int i = 0; i < 8; ++i)
    keys.emplace_back((base.k[0] & ~1) | (i & 1), (base.k[1] & ~1) | ((i >> 1) & 1), (base.k[2] & ~1) | ((i >> 2) & 1));
  return keys;
}

TEST(Morton, RoundTripAndChildIndex) {
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const OcTreeKey key(rng() & 0xffff, rng() & 0xffff, rng() & 0xffff);
    const uint64_t code = mortonCode(key);
    EXPECT_EQ(keyFromMorton(code), key);
    for (int level = 0; level < 16; ++level)
      ASSERT_EQ((code >> (3 * level)) & 7, octomap::computeChildIdx(key, level));
  }
}

TEST(SemanticOcTree, PrunesAndExpandsLikeOctomap) {
  SemanticOcTree tree(0.1);
  octomap::OcTree reference(0.1);
  const std::vector<OcTreeKey> keys = childrenOfOneParent(reference);
  std::vector<VoxelObservation> misses;
  for (const OcTreeKey& k : keys) {
    misses.push_back({mortonCode(k), kFreeClassId, false, {}});
    reference.updateNode(k, false);
  }
  tree.integrateObservations(misses);
  // Eight equal leaves collapse into their parent: the path root..depth 15.
  EXPECT_EQ(reference.size(), 16u);
  EXPECT_EQ(tree.size(), reference.size());
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);
  unsigned depth = 0;
  ASSERT_NE(tree.search(keys[3], 0), nullptr);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) depth = it.getDepth();
  EXPECT_EQ(depth, 15u);

  // A hit in one child expands the pruned parent again.
  tree.integrateHit(keys[5], 1);
  reference.updateNode(keys[5], true);
  EXPECT_EQ(reference.size(), 24u);
  EXPECT_EQ(tree.size(), reference.size());
  EXPECT_EQ(tree.getNumLeafNodes(), 8u);

  // Full expansion gives both trees the same number of nodes.
  tree.expand();
  reference.expand();
  EXPECT_EQ(tree.size(), reference.size());
  EXPECT_EQ(tree.getNumLeafNodes(), reference.getNumLeafNodes());
}

TEST(SemanticOcTree, SaturatedFreeSpaceStaysPruned) {
  SemanticOcTree tree(0.1);
  const std::vector<OcTreeKey> keys = childrenOfOneParent(octomap::OcTree(0.1));
  for (int round = 0; round < 12; ++round) {
    std::vector<VoxelObservation> misses;
    for (const OcTreeKey& k : keys) misses.push_back({mortonCode(k), kFreeClassId, false, {}});
    tree.integrateObservations(misses);
  }
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);
  const size_t size = tree.size();
  tree.integrateMiss(keys[2]);  // cannot change a clamped free leaf
  EXPECT_EQ(tree.size(), size);
  EXPECT_NEAR(tree.search(keys[2])->getLogOdds(), tree.model().clamp_min, 1e-6);
}

// Random hits and misses with one class: every voxel equals octomap::OcTree's.
TEST(SemanticOcTree, OneClassBatchesMatchOctree) {
  SemanticOcTree tree(0.1);
  octomap::OcTree reference(0.1);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(0, 15);
  for (int batch = 0; batch < 60; ++batch) {
    std::vector<VoxelObservation> obs;
    octomap::KeySet used;
    for (int i = 0; i < 200; ++i) {
      const OcTreeKey k = reference.coordToKey(0.1 * coord(rng), 0.1 * coord(rng), 0.1 * coord(rng));
      if (!used.insert(k).second) continue;
      const bool hit = rng() % 4 == 0;
      obs.push_back({mortonCode(k), hit ? uint16_t(1) : kFreeClassId, false, {}});
      reference.updateNode(k, hit);
    }
    tree.integrateObservations(obs);
  }
  size_t compared = 0;
  for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it) {
    const SemanticOcTreeNode* node = tree.search(it.getKey());
    ASSERT_NE(node, nullptr);
    ASSERT_NEAR(node->getLogOdds(), it->getLogOdds(), 1e-5);
    ++compared;
  }
  EXPECT_GT(compared, 100u);
  EXPECT_EQ(tree.getNumLeafNodes(), reference.getNumLeafNodes());
}

TEST(SemanticOcTree, InnerNodesHoldFusedChildrenAndMaxOccupancy) {
  SemanticOcTree tree(test::makeOptions(4, 3));
  test::fillRandomScene(tree, 5);
  size_t checked = 0;
  for (auto it = tree.begin_tree(); it != tree.end_tree(); ++it) {
    if (it.isLeaf()) continue;
    const SemanticOcTreeNode* node = &*it;
    std::vector<const SemanticLogOdds*> children;
    float max_value = -1e9f;
    for (unsigned i = 0; i < 8; ++i)
      if (tree.nodeChildExists(node, i)) {
        children.push_back(&tree.getNodeChild(node, i)->semantics());
        max_value = std::max(max_value, tree.getNodeChild(node, i)->getLogOdds());
      }
    ASSERT_EQ(node->semantics(), SemanticLogOdds::fuse(children.data(), static_cast<int>(children.size()), tree.model()));
    ASSERT_EQ(node->getLogOdds(), max_value);
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  // Leaves: occupancy is the log-sum-exp of the semantics.
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    ASSERT_EQ(it->getLogOdds(), it->semantics().occupancyLogOdds());
}

TEST(SemanticOcTree, OtFileRoundTrip) {
  SemanticOcTreeOptions options = test::makeOptions(5, 3, 0.1);
  options.sensor_model.label_confidence = 0.9;
  options.sensor_model.prob_hit = 0.65;
  SemanticOcTree tree(options);
  test::fillRandomScene(tree, 9);
  ASSERT_GT(tree.getNumLeafNodes(), 1000u);

  std::stringstream file;
  ASSERT_TRUE(tree.write(file));
  const std::string bytes = file.str();
  EXPECT_NE(bytes.find("id SemanticOcTree"), std::string::npos);
  EXPECT_EQ(bytes.find("ColorOcTree"), std::string::npos);

  std::istringstream in(bytes);
  const std::unique_ptr<SemanticOcTree> copy = SemanticOcTree::read(in);
  EXPECT_TRUE(*copy == tree);
  EXPECT_EQ(copy->size(), tree.size());
  EXPECT_TRUE(copy->palette() == tree.palette());
  EXPECT_EQ(copy->model().num_stored_classes, 3);
  EXPECT_EQ(copy->options().sensor_model.label_confidence, 0.9);
  EXPECT_EQ(copy->options().sensor_model.prob_hit, 0.65);
  for (auto a = tree.begin_tree(), b = copy->begin_tree(); a != tree.end_tree(); ++a, ++b) ASSERT_TRUE(*a == *b);

  // OctoMap's generic reader finds the type through its factory.
  std::istringstream generic(bytes);
  std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(generic));
  ASSERT_NE(any, nullptr);
  auto* semantic = dynamic_cast<SemanticOcTree*>(any.get());
  ASSERT_NE(semantic, nullptr);
  EXPECT_TRUE(*semantic == tree);
}

TEST(SemanticOcTree, CorruptOtFilesThrowAndNeverCrash) {
  SemanticOcTree tree(test::makeOptions(3, 2, 0.2));
  test::fillRandomScene(tree, 2, 2);
  std::stringstream file;
  tree.write(file);
  const std::string bytes = file.str();
  const size_t data_start = bytes.find("data\n") + 5;
  // Every truncation inside the data throws.
  for (size_t cut = data_start; cut < bytes.size(); cut += 1 + (bytes.size() - data_start) / 300) {
    std::istringstream in(bytes.substr(0, cut));
    EXPECT_THROW(SemanticOcTree::read(in), std::runtime_error) << "cut at " << cut;
  }
  // Random byte flips: either a descriptive error or a valid tree, never a crash.
  std::mt19937 rng(1);
  int rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string corrupt = bytes;
    for (int f = 0; f < 4; ++f) corrupt[data_start + rng() % (bytes.size() - data_start)] ^= 1 + rng() % 255;
    std::istringstream in(corrupt);
    try {
      const auto t = SemanticOcTree::read(in);
      for (auto it = t->begin_leafs(); it != t->end_leafs(); ++it) t->validateSemantics(it->semantics(), "leaf");
    } catch (const std::runtime_error&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 100);
  std::istringstream wrong_type("# Octomap OcTree file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n");
  EXPECT_THROW(SemanticOcTree::read(wrong_type), std::runtime_error);
}

TEST(SemanticOcTree, OptionsOnlyChangeWhileEmpty) {
  SemanticOcTree tree(test::makeOptions(3, 3));
  tree.integrateHit(tree.coordToKey(0.0, 0.0, 0.0), 2);
  EXPECT_THROW(tree.setOptions(test::makeOptions(4, 3)), std::logic_error);
  tree.clear();
  EXPECT_NO_THROW(tree.setOptions(test::makeOptions(4, 3)));
  EXPECT_EQ(tree.model().num_classes, 4);
  SemanticOcTreeOptions bad = test::makeOptions(2, 9);
  EXPECT_THROW(SemanticOcTree{bad}, std::invalid_argument);
}

TEST(SemanticOcTree, PriorIsTheNewVoxelValue) {
  SemanticOcTreeOptions options = test::makeOptions(4, 3);
  options.sensor_model.prior_occupancy = 0.3;
  SemanticOcTree tree(options);
  const OcTreeKey k = tree.coordToKey(0.3, 0.3, 0.3);
  tree.integrateMiss(k);
  // A miss moves the occupancy to the inverse model's: logit(p_miss).
  EXPECT_NEAR(tree.search(k)->getLogOdds(), std::log(0.4 / 0.6), 1e-5);
  EXPECT_NEAR(tree.prior().occupancyLogOdds(), std::log(0.3 / 0.7), 1e-6);
}

TEST(SemanticOcTree, OccupancyOnlyUpdatesKeepLeavesConsistent) {
  SemanticOcTree tree(test::makeOptions(3, 3));
  const OcTreeKey k = tree.coordToKey(1.0, 1.0, 1.0);
  tree.integrateHit(k, 2);
  const float before = tree.search(k)->getLogOdds();
  tree.updateNode(k, 0.5f);
  const SemanticOcTreeNode* node = tree.search(k);
  EXPECT_NEAR(node->getLogOdds(), before + 0.5f, 1e-5);
  EXPECT_EQ(node->getLogOdds(), node->semantics().occupancyLogOdds());
  EXPECT_EQ(node->semantics().mostLikelyClass(), 2);
}

TEST(SemanticOcTree, SetLeafAndClearReplaceDeepSubtrees) {
  // A coarse leaf over voxels several levels down (OctoMap's deleteNodeChild() alone
  // aborts on a child that has children).
  SemanticOcTree tree(test::makeOptions(3, 2, 0.2));
  const OcTreeKey a = tree.coordToKey(0.1, 0.1, 0.1), b = tree.coordToKey(1.3, 0.7, 0.5);
  tree.integrateHit(a, 1);
  tree.integrateHit(b, 2);
  const size_t before = tree.size();
  tree.setLeaf(a, 11, SemanticLogOdds(1.5f), false, {});
  EXPECT_LT(tree.size(), before);
  EXPECT_EQ(tree.size(), tree.calcNumNodes());
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);
  EXPECT_EQ(tree.search(b)->semantics(), SemanticLogOdds(1.5f));

  tree.integrateHit(a, 1);
  tree.integrateHit(b, 3);
  EXPECT_EQ(tree.clearToFree(octomap::point3d(-20, -20, -20), octomap::point3d(20, 20, 20)), 1u);
  EXPECT_EQ(tree.size(), tree.calcNumNodes());
  EXPECT_EQ(tree.search(b)->getLogOdds(), tree.model().clamp_min);
}

TEST(SemanticOcTree, AssignLeavesRebuildsTheTree) {
  SemanticOcTree tree(test::makeOptions(4, 2, 0.2));
  test::fillRandomScene(tree, 21, 3);
  std::vector<LeafAssignment> leaves;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const unsigned shift = 3 * (16 - it.getDepth());
    leaves.push_back({mortonCode(it.getKey()) >> shift << shift, static_cast<uint8_t>(it.getDepth()), it->semantics()});
  }
  ASSERT_GT(leaves.size(), 1000u);
  SemanticOcTree copy(tree.options());
  copy.integrateHit(copy.coordToKey(9.0, 9.0, 9.0), 1);  // replaced
  copy.assignLeaves(leaves);
  EXPECT_EQ(copy.size(), tree.size());
  EXPECT_EQ(copy.getNumLeafNodes(), tree.getNumLeafNodes());
  // Same leaves, occupancy and Alg. 2 in every inner node (colour is not assigned).
  for (auto a = tree.begin_tree(), b = copy.begin_tree(); a != tree.end_tree(); ++a, ++b) {
    ASSERT_EQ(a.getKey(), b.getKey());
    ASSERT_EQ(a.getDepth(), b.getDepth());
    ASSERT_EQ(a->semantics(), b->semantics());
    ASSERT_EQ(a->getValue(), b->getValue());
  }
}

TEST(SemanticOcTree, AssignLeavesPrunesIdenticalSiblingsAndRejectsBadInput) {
  SemanticOcTree tree(test::makeOptions(3, 2, 0.2));
  const SemanticLogOdds free_space(-2.0f);
  std::vector<LeafAssignment> eight;
  for (uint64_t i = 0; i < 8; ++i) eight.push_back({(uint64_t(5) << 3) + i, 16, free_space});
  tree.assignLeaves(eight);
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);  // pruned into their parent
  auto it = tree.begin_leafs();
  EXPECT_EQ(it.getDepth(), 15u);
  EXPECT_EQ(it->semantics(), free_space);

  std::vector<LeafAssignment> unsorted{{16, 16, free_space}, {8, 16, free_space}};
  EXPECT_THROW(tree.assignLeaves(unsorted), std::invalid_argument);
  std::vector<LeafAssignment> overlapping{{0, 15, free_space}, {3, 16, free_space}};
  EXPECT_THROW(tree.assignLeaves(overlapping), std::invalid_argument);
  std::vector<LeafAssignment> misaligned{{4, 15, free_space}};
  EXPECT_THROW(tree.assignLeaves(misaligned), std::invalid_argument);
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);  // unchanged
}

TEST(MapStatistics, NormalisedEntropyWeighsVolume) {
  SemanticOcTree tree(test::makeOptions(2, 2, 0.1));
  const std::vector<OcTreeKey> keys = childrenOfOneParent(octomap::OcTree(0.1));
  std::vector<VoxelObservation> misses;
  for (const OcTreeKey& k : keys) misses.push_back({mortonCode(k), kFreeClassId, false, {}});
  tree.integrateObservations(misses);  // one leaf of 8 voxels
  const OcTreeKey other = tree.coordToKey(-5.0, -5.0, -5.0);
  tree.integrateHit(other, 1);  // one voxel
  const MapStatistics stats = computeStatistics(tree);
  EXPECT_EQ(stats.leaves, 2u);
  EXPECT_DOUBLE_EQ(stats.voxels, 9.0);
  const double h_free = cellEntropy(tree.search(keys[0])->semantics(), 2);
  const double h_hit = cellEntropy(tree.search(other)->semantics(), 2);
  EXPECT_NEAR(stats.normalised_entropy, (8 * h_free + h_hit) / 9, 1e-9);
  EXPECT_GT(stats.memory_bytes, tree.size() * sizeof(SemanticOcTreeNode));
}

}  // namespace
}  // namespace roam
