// What map consensus reads, writes and sends: full class vectors of octree leaves
// (LogOddsExpansion, LeafField), the walk over several maps' leaves, and the link
// (MapSender -> NeighbourMapBuffer).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "consensus_test_maps.h"
#include "roam_consensus/log_odds_expansion.h"
#include "roam_consensus/map_discrepancy.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/neighbour_map_buffer.h"

namespace roam {
namespace {

std::unique_ptr<SemanticOcTree> observedMap(uint32_t seed, double x0 = 0.0) {
  auto tree = std::make_unique<SemanticOcTree>(test_maps::mapOptions());
  test_maps::apply(test_maps::observeBox(*tree, x0, 0.0, x0 + 2.0, 2.0, seed), *tree);
  return tree;
}

TEST(LogOddsExpansion, OthersIsSpreadEvenlyAndTruncationRestoresTheCell) {
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  const LogOddsExpansion expansion(o.palette, 3);
  const ClassLogOdds entries[] = {{4, 1.5f}, {2, -0.5f}};
  SemanticLogOdds s;
  s.assign(entries, 2, -1.0f);
  float h[5];
  expansion.expand(s, h);
  const float share = -1.0f - std::log(3.0f);
  EXPECT_FLOAT_EQ(h[0], share);
  EXPECT_FLOAT_EQ(h[1], -0.5f);
  EXPECT_FLOAT_EQ(h[2], share);
  EXPECT_FLOAT_EQ(h[3], 1.5f);
  EXPECT_FLOAT_EQ(h[4], share);
  const SemanticLogOdds back = expansion.truncate(h);
  ASSERT_EQ(back.size(), 2);  // the three equal classes stay in `others`
  EXPECT_EQ(back[0].class_id, 4);
  EXPECT_EQ(back[1].class_id, 2);
  EXPECT_NEAR(back.others(), -1.0f, 1e-6);
  // Distinct classes beyond K_s merge into others = log sum exp.
  const float distinct[5] = {0.1f, 2.0f, -1.0f, 1.0f, 0.5f};
  const SemanticLogOdds t = expansion.truncate(distinct);
  ASSERT_EQ(t.size(), 3);
  EXPECT_EQ(t[0].class_id, 2);
  EXPECT_EQ(t[1].class_id, 4);
  EXPECT_EQ(t[2].class_id, 5);
  EXPECT_NEAR(t.others(), std::log(std::exp(0.1) + std::exp(-1.0)), 1e-6);
  // The prior stores no class, as the tree's.
  expansion.expand(SemanticLogOdds(0.0f), h);
  const SemanticLogOdds prior = expansion.truncate(h);
  EXPECT_EQ(prior.size(), 0);
  EXPECT_NEAR(prior.others(), 0.0f, 1e-6);
}

TEST(LogOddsExpansion, FieldHoldsEveryLeafAsACube) {
  const auto owned = observedMap(3);
  const SemanticOcTree& tree = *owned;
  const LogOddsExpansion expansion(tree.palette(), 3);
  const LeafField field = expansion.field(tree);
  ASSERT_EQ(field.size(), tree.getNumLeafNodes());
  size_t i = 0;
  bool pruned = false;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it, ++i) {
    ASSERT_EQ(field.depth(i), it.getDepth());
    ASSERT_EQ(field.start(i), mortonCode(it.getKey()) >> (3 * (16 - it.getDepth())) << (3 * (16 - it.getDepth())));
    const SemanticLogOdds back = expansion.truncate(field.values(i));
    ASSERT_EQ(back.size(), it->semantics().size());
    for (int k = 0; k < back.size(); ++k) ASSERT_EQ(back[k].class_id, it->semantics()[k].class_id);
    ASSERT_LE(maxLogOddsDifference(back, it->semantics(), 5), 1e-6f);
    if (i > 0) {
      ASSERT_GE(field.start(i), field.end(i - 1));
    }
    pruned = pruned || it.getDepth() < 16;
  }
  EXPECT_TRUE(pruned);
}

LeafField cubes(const std::vector<std::pair<uint64_t, unsigned>>& list) {
  LeafField f(1);
  for (const auto& [start, depth] : list) *f.append(start, depth) = static_cast<float>(start);
  return f;
}

TEST(LeafField, PiecesSplitNestedCubesAndSkipGaps) {
  // a: one depth-15 cube [0, 8) and a voxel at 20; b: voxels 3 and 9, a depth-14 cube [64, 128).
  const LeafField a = cubes({{0, 15}, {20, 16}}), b = cubes({{3, 16}, {9, 16}, {64, 14}});
  std::vector<std::tuple<uint64_t, uint64_t, long, long>> pieces;
  forEachPiece({&a, &b}, [&](uint64_t s, uint64_t e, const long* c) { pieces.emplace_back(s, e, c[0], c[1]); });
  const std::vector<std::tuple<uint64_t, uint64_t, long, long>> expected{
      {0, 3, 0, -1}, {3, 4, 0, 0}, {4, 8, 0, -1}, {9, 10, -1, 1}, {20, 21, 1, -1}, {64, 128, -1, 2}};
  EXPECT_EQ(pieces, expected);
  std::vector<std::pair<uint64_t, unsigned>> split;
  forEachAlignedCube(0, 3, [&](uint64_t s, unsigned d) { split.emplace_back(s, d); });
  forEachAlignedCube(4, 8, [&](uint64_t s, unsigned d) { split.emplace_back(s, d); });
  forEachAlignedCube(8, 80, [&](uint64_t s, unsigned d) { split.emplace_back(s, d); });
  const std::vector<std::pair<uint64_t, unsigned>> cubes_expected{
      {0, 16}, {1, 16}, {2, 16}, {4, 16}, {5, 16}, {6, 16}, {7, 16}, {8, 15}, {16, 15}, {24, 15},
      {32, 15}, {40, 15}, {48, 15}, {56, 15}, {64, 15}, {72, 15}};
  EXPECT_EQ(split, cubes_expected);
}

TEST(MapLink, DeltasKeepTheReceiversCopyWithinTheThreshold) {
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  MapSenderOptions exact;
  exact.delta.min_change = 0.0f;
  MapSender sender(o), exact_sender(o, exact);
  NeighbourMapBuffer buffer(o), exact_buffer(o);
  SemanticOcTree map(o);
  for (int step = 0; step < 5; ++step) {
    // New ground each step, and the last box seen again: a delta holds those two boxes.
    test_maps::apply(test_maps::observeBox(map, 2.0 * step, 0.0, 2.0 * step + 2.0, 2.0, 60 + step), map);
    if (step > 0) test_maps::apply(test_maps::observeBox(map, 2.0 * step - 2.0, 0.0, 2.0 * step, 2.0, 80), map);
    const MapMessage m = sender.encode(map), e = exact_sender.encode(map);
    EXPECT_EQ(m.version, static_cast<uint64_t>(step + 1));
    EXPECT_EQ(m.delta, step > 0);
    buffer.receive(7, m.version, m.payload.data(), m.payload.size());
    exact_buffer.receive(7, e.version, e.payload.data(), e.payload.size());
    EXPECT_LE(compareMaps(*buffer.map(7), map).max_abs, 0.01 + 1e-6);
    EXPECT_EQ(compareMaps(*exact_buffer.map(7), map).max_abs, 0.0);  // min_change 0: exact
    // The last delta holds two of the five boxes.
    if (step == 4) {
      EXPECT_LT(m.payload.size(), 0.5 * MapCodec::encode(map, MapEncodeOptions()).size());
    }
  }
  // The buffer hands each neighbour once per integration.
  const std::vector<NeighbourMap> fresh = buffer.takeFresh();
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_EQ(fresh[0].robot, 7);
  EXPECT_EQ(fresh[0].map, buffer.map(7));
  EXPECT_TRUE(buffer.takeFresh().empty());
}

TEST(MapLink, AMissedDeltaWaitsForTheNextFullMap) {
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  MapSenderOptions options;
  options.full_period = 3;
  MapSender sender(o, options);
  NeighbourMapBuffer buffer(o);
  SemanticOcTree map(o);
  std::vector<MapMessage> messages;
  for (int step = 0; step < 4; ++step) {
    test_maps::apply(test_maps::observeBox(map, 0.4 * step, 0.0, 0.4 * step + 2.0, 2.0, 70 + step), map);
    messages.push_back(sender.encode(map));
  }
  EXPECT_FALSE(messages[0].delta);
  EXPECT_TRUE(messages[1].delta);
  EXPECT_TRUE(messages[2].delta);
  EXPECT_FALSE(messages[3].delta);  // version 4 = 1 + full_period
  // A delta before any full map, then a gap (version 2 lost).
  EXPECT_THROW(buffer.receive(1, 2, messages[1].payload.data(), messages[1].payload.size()), std::runtime_error);
  buffer.receive(1, 1, messages[0].payload.data(), messages[0].payload.size());
  EXPECT_THROW(buffer.receive(1, 3, messages[2].payload.data(), messages[2].payload.size()), std::runtime_error);
  EXPECT_EQ(buffer.map(1), nullptr);
  EXPECT_TRUE(buffer.takeFresh().empty());
  buffer.receive(1, 4, messages[3].payload.data(), messages[3].payload.size());
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, 0.01 + 1e-6);
  // Garbage and maps of other parameters leave the copy alone.
  const SemanticOcTree* before = buffer.map(1);
  const std::vector<uint8_t> garbage(40, 7);
  EXPECT_THROW(buffer.receive(1, 5, garbage.data(), garbage.size()), std::runtime_error);
  SemanticOcTreeOptions other = o;
  other.resolution = 0.1;
  SemanticOcTree other_map(other);
  other_map.integrateHit(other_map.coordToKey(0.0, 0.0, 0.0), 1);
  const std::vector<uint8_t> foreign = MapCodec::encode(other_map, MapEncodeOptions());
  EXPECT_THROW(buffer.receive(1, 5, foreign.data(), foreign.size()), std::runtime_error);
  EXPECT_EQ(buffer.map(1), before);
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, 0.01 + 1e-6);
  buffer.forget(1);
  EXPECT_EQ(buffer.map(1), nullptr);
  // After restart() (the neighbour came back) the next message is full again.
  sender.restart();
  const MapMessage again = sender.encode(map);
  EXPECT_EQ(again.version, 5u);
  EXPECT_EQ(sender.version(), 5u);
  EXPECT_FALSE(again.delta);
  buffer.receive(1, again.version, again.payload.data(), again.payload.size());
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, 0.0);
}

TEST(CompareMaps, UnknownSpaceIsThePrior) {
  const auto owned_a = observedMap(5), owned_b = observedMap(5, 10.0);
  const SemanticOcTree &a = *owned_a, &b = *owned_b;
  const SemanticOcTree empty(test_maps::mapOptions());
  const MapDifference d = compareMaps(a, empty), same = compareMaps(a, a);
  EXPECT_GT(d.max_abs, 1.0);
  EXPECT_GT(d.squared, 0.0);
  EXPECT_EQ(same.max_abs, 0.0);
  EXPECT_EQ(same.squared, 0.0);
  // A map and its shifted copy differ on both footprints.
  EXPECT_NEAR(compareMaps(a, b).squared, compareMaps(a, empty).squared + compareMaps(b, empty).squared,
              1e-6 * compareMaps(a, b).squared);
}

}  // namespace
}  // namespace roam
