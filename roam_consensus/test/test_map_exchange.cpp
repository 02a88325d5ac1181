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
#include "roam_consensus/map_rounds.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/neighbour_map_buffer.h"
#include "roam_consensus/team_mean_map.h"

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
  exact.encode.log_odds_step = 0.0f;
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
    buffer.receive(7, m.version, step, m.payload.data(), m.payload.size());
    exact_buffer.receive(7, e.version, step, e.payload.data(), e.payload.size());
    EXPECT_LE(compareMaps(*buffer.map(7), map).max_abs, 0.01 + 1e-6);
    EXPECT_EQ(compareMaps(*exact_buffer.map(7), map).max_abs, 0.0);  // min_change 0: exact
    // The last delta holds two of the five boxes.
    if (step == 4) {
      EXPECT_LT(m.payload.size(), 0.5 * MapCodec::encode(map, MapEncodeOptions()).size());
    }
  }
  // The buffer hands each neighbour once, in the round of its newest message.
  const NeighbourMapBuffer::RoundMaps round = buffer.takeRound(4);
  ASSERT_EQ(round.maps.size(), 1u);
  EXPECT_EQ(round.maps[0].robot, 7);
  EXPECT_EQ(round.maps[0].map, buffer.map(7));
  EXPECT_TRUE(round.other_round.empty());
  EXPECT_TRUE(buffer.takeRound(4).maps.empty());
}

TEST(MapLink, ARoundTakesOnlyTheMapsSentForIt) {
  // Robot 1's map is of round 7; robot 2's came for round 6 (too late for it) or its
  // clock is behind: integrating it in round 7 would pair it with another map than
  // robot 2 pairs ours with.
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  SemanticOcTree map(o);
  test_maps::apply(test_maps::observeBox(map, 0.0, 0.0, 1.0, 1.0, 90), map);
  MapSender one(o), two(o);
  const MapMessage m1 = one.encode(map), m2 = two.encode(map);
  NeighbourMapBuffer buffer(o);
  buffer.receive(1, m1.version, 7, m1.payload.data(), m1.payload.size());
  buffer.receive(2, m2.version, 6, m2.payload.data(), m2.payload.size());
  const NeighbourMapBuffer::RoundMaps round = buffer.takeRound(7);
  ASSERT_EQ(round.maps.size(), 1u);
  EXPECT_EQ(round.maps[0].robot, 1);
  ASSERT_EQ(round.other_round.size(), 1u);
  EXPECT_EQ(round.other_round[0], std::make_pair(2, int64_t{6}));
  const NeighbourMapBuffer::RoundMaps next = buffer.takeRound(7);
  EXPECT_TRUE(next.maps.empty());
  EXPECT_TRUE(next.other_round.empty());
  EXPECT_NE(buffer.map(2), nullptr);  // the copy stays for the deltas after it
}

TEST(MapRounds, StampsNameTheRoundTheyStart) {
  const MapRounds rounds(5.0, 2.5);
  EXPECT_EQ(rounds.roundAt(1797190652.3), 359438130);
  EXPECT_EQ(rounds.roundAt(-0.1), -1);
  EXPECT_DOUBLE_EQ(rounds.start(359438130), 1797190650.0);
  EXPECT_EQ(rounds.roundOfStamp(1797190650.0), std::optional<int64_t>(359438130));
  EXPECT_EQ(rounds.roundOfStamp(1797190650.0004), std::optional<int64_t>(359438130));
  EXPECT_FALSE(rounds.roundOfStamp(1797190651.0));  // another t_m^pub, or no rounds
  EXPECT_FALSE(rounds.roundOfStamp(std::nan("")));
  EXPECT_FALSE(rounds.roundOfStamp(1e300));
  const MapRounds fast(0.5, 0.25);
  EXPECT_EQ(fast.roundOfStamp(fast.start(3594381301)), std::optional<int64_t>(3594381301));
  EXPECT_THROW(MapRounds(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(MapRounds(5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(MapRounds(5.0, 0.0), std::invalid_argument);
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
  // A delta before any full map, then a gap (version 2 lost): the buffer asks robot 1
  // for a full map until one comes.
  EXPECT_TRUE(buffer.awaitingFullMap().empty());
  EXPECT_THROW(buffer.receive(1, 2, 0, messages[1].payload.data(), messages[1].payload.size()), std::runtime_error);
  EXPECT_EQ(buffer.awaitingFullMap(), std::vector<int>{1});
  buffer.receive(1, 1, 0, messages[0].payload.data(), messages[0].payload.size());
  EXPECT_TRUE(buffer.awaitingFullMap().empty());
  EXPECT_THROW(buffer.receive(1, 3, 0, messages[2].payload.data(), messages[2].payload.size()), std::runtime_error);
  EXPECT_EQ(buffer.map(1), nullptr);
  EXPECT_EQ(buffer.awaitingFullMap(), std::vector<int>{1});
  EXPECT_TRUE(buffer.takeRound(0).maps.empty());
  buffer.receive(1, 4, 0, messages[3].payload.data(), messages[3].payload.size());
  EXPECT_TRUE(buffer.awaitingFullMap().empty());
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, 0.01 + 1e-6);
  // Garbage and maps of other parameters leave the copy alone.
  const SemanticOcTree* before = buffer.map(1);
  const std::vector<uint8_t> garbage(40, 7);
  EXPECT_THROW(buffer.receive(1, 5, 0, garbage.data(), garbage.size()), std::runtime_error);
  SemanticOcTreeOptions other = o;
  other.resolution = 0.1;
  SemanticOcTree other_map(other);
  other_map.integrateHit(other_map.coordToKey(0.0, 0.0, 0.0), 1);
  const std::vector<uint8_t> foreign = MapCodec::encode(other_map, MapEncodeOptions());
  EXPECT_THROW(buffer.receive(1, 5, 0, foreign.data(), foreign.size()), std::runtime_error);
  EXPECT_EQ(buffer.map(1), before);
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, 0.01 + 1e-6);
  buffer.forget(1);
  EXPECT_EQ(buffer.map(1), nullptr);
  // After restart() (the neighbour came back) the next message is full again.
  sender.restart();
  EXPECT_GT(sender.receiversCopy().getNumLeafNodes(), 0u);  // what the receivers hold until then
  const MapMessage again = sender.encode(map);
  EXPECT_EQ(again.version, 5u);
  EXPECT_EQ(sender.version(), 5u);
  EXPECT_FALSE(again.delta);
  buffer.receive(1, again.version, 0, again.payload.data(), again.payload.size());
  // A full map: every log-odds to the nearest step.
  EXPECT_LE(compareMaps(*buffer.map(1), map).max_abs, options.encode.log_odds_step / 2 + 1e-6);
}

TEST(TeamMeanMap, IsTheMeanOfEveryMapWithThePriorWhereOneKnowsNothing) {
  // Three overlapping maps and one apart; brute force per voxel of the union: the mean
  // of the expanded vectors (h_0 where a map has no leaf), truncated to K_s.
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  const auto a = observedMap(1, 0.0), b = observedMap(2, 1.0), c = observedMap(3, 1.6), d = observedMap(4, 6.0);
  const std::vector<const SemanticOcTree*> maps{a.get(), b.get(), c.get(), d.get()};
  const TeamMeanMap mean(7, maps, o);
  EXPECT_EQ(mean.round(), 7);
  SemanticOcTree out(o);
  mean.writeTo(out);
  const LogOddsExpansion expansion(o.palette, o.num_stored_classes);
  const int K = expansion.numClasses();
  std::vector<float> prior(K), h(K), mean_h(K);
  std::vector<double> sum(K);
  expansion.expand(out.prior(), prior.data());
  size_t checked = 0;
  for (const SemanticOcTree* m : maps) {
    for (auto it = m->begin_leafs(16), end = m->end_leafs(); it != end; ++it) {
      const octomap::OcTreeKey key = it.getKey();
      std::fill(sum.begin(), sum.end(), 0.0);
      for (const SemanticOcTree* other : maps) {
        const SemanticOcTreeNode* node = other->search(key);
        if (node) expansion.expand(node->semantics(), h.data());
        for (int k = 0; k < K; ++k) sum[k] += node ? h[k] : prior[k];
      }
      for (int k = 0; k < K; ++k) mean_h[k] = static_cast<float>(sum[k] / 4.0);
      const SemanticOcTreeNode* got = out.search(key);
      ASSERT_NE(got, nullptr);
      ASSERT_LE(maxLogOddsDifference(got->semantics(), expansion.truncate(mean_h.data()), K), 1e-5f)
          << "voxel " << key[0] << " " << key[1] << " " << key[2];
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  // Nothing outside the union.
  EXPECT_EQ(out.search(out.coordToKey(20.0, 20.0, 0.5)), nullptr);
  EXPECT_THROW(TeamMeanMap(0, {}, o), std::invalid_argument);
  EXPECT_THROW(TeamMeanMap(0, {a.get(), nullptr}, o), std::invalid_argument);
  SemanticOcTreeOptions other = o;
  other.resolution = 0.1;
  const SemanticOcTree foreign(other);
  EXPECT_THROW(TeamMeanMap(0, {a.get(), &foreign}, o), std::invalid_argument);
  SemanticOcTree foreign_out(other);
  EXPECT_THROW(mean.writeTo(foreign_out), std::invalid_argument);
  SemanticOcTreeOptions other_prior = o;
  other_prior.sensor_model.prior_occupancy = 0.3;
  const SemanticOcTree unlike(other_prior);
  EXPECT_THROW(TeamMeanMap(0, {a.get(), &unlike}, o), std::invalid_argument);
}

TEST(MapLink, APredictedDeltaNeedsTheMeanOfTheRoundBefore) {
  // Robot 1 sends a full map for round 3, then a delta against the team's mean map of
  // round 3 for round 4. A receiver with that mean rebuilds robot 1's copy exactly; one
  // without it, with the mean of another round, or whose last map of robot 1 was not of
  // the mean's round (it came late, the mean left it out) asks for a full map.
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  MapSender sender(o);
  const auto first = observedMap(5, 0.0), neighbour = observedMap(6, 1.0);
  const MapMessage full = sender.encode(*first);
  auto mean = std::make_shared<const TeamMeanMap>(3, std::vector<const SemanticOcTree*>{&sender.receiversCopy(),
                                                                                          neighbour.get()}, o);
  SemanticOcTree later(o);
  test_maps::apply(test_maps::observeBox(later, 0.0, 0.0, 2.0, 2.0, 5), later);
  test_maps::apply(test_maps::observeBox(later, 2.0, 0.0, 3.0, 2.0, 9), later);
  const MapMessage delta = sender.encode(later, mean.get());
  ASSERT_TRUE(delta.delta);
  ASSERT_TRUE(delta.predicted);
  const auto receive = [&](NeighbourMapBuffer& buffer, int64_t full_round, bool predicted) {
    buffer.receive(1, full.version, full_round, full.payload.data(), full.payload.size());
    buffer.receive(1, delta.version, 4, delta.payload.data(), delta.payload.size(), predicted);
  };
  NeighbourMapBuffer with(o);
  with.setRoundMean(mean);
  receive(with, 3, true);
  EXPECT_EQ(compareMaps(*with.map(1), sender.receiversCopy()).max_abs, 0.0);
  EXPECT_LE(compareMaps(*with.map(1), later).max_abs, 0.01 + 1e-6);
  // The same delta read as one against robot 1's last message is wrong where the mean
  // and that message differ: the flag matters.
  NeighbourMapBuffer unflagged(o);
  unflagged.setRoundMean(mean);
  receive(unflagged, 3, false);
  EXPECT_GT(compareMaps(*unflagged.map(1), sender.receiversCopy()).max_abs, 0.1);

  NeighbourMapBuffer without(o), other_round(o), late(o);
  other_round.setRoundMean(std::make_shared<const TeamMeanMap>(
      2, std::vector<const SemanticOcTree*>{&sender.receiversCopy(), neighbour.get()}, o));
  late.setRoundMean(mean);
  for (auto [buffer, full_round] : {std::make_pair(&without, 3), std::make_pair(&other_round, 3),
                                    std::make_pair(&late, 2)}) {
    EXPECT_THROW(receive(*buffer, full_round, true), std::runtime_error);
    EXPECT_EQ(buffer->map(1), nullptr);
    EXPECT_EQ(buffer->awaitingFullMap(), std::vector<int>{1});
  }
  // A full message that says it is predicted is a full message.
  NeighbourMapBuffer flagged_full(o);
  flagged_full.receive(1, full.version, 3, full.payload.data(), full.payload.size(), true);
  EXPECT_LE(compareMaps(*flagged_full.map(1), *first).max_abs, kMapMessageLogOddsStep / 2 + 1e-6);
}

TEST(MapLink, WithoutAPeriodOnlyTheFirstMapAndThoseAfterARestartAreFull) {
  // The default: a receiver that missed a delta asks for a full map (roam/Consensus
  // restarts the sender), so none is sent by the calendar.
  const SemanticOcTreeOptions o = test_maps::mapOptions();
  EXPECT_EQ(MapSenderOptions().full_period, 0);
  MapSender sender(o);
  SemanticOcTree map(o);
  std::vector<bool> full;
  for (int step = 0; step < 30; ++step) {
    test_maps::apply(test_maps::observeBox(map, 0.2 * step, 0.0, 0.2 * step + 1.0, 1.0, 100 + step), map);
    if (step == 20) sender.restart();
    full.push_back(!sender.encode(map).delta);
  }
  for (int step = 0; step < 30; ++step) EXPECT_EQ(full[step], step == 0 || step == 20) << "message " << step + 1;
  MapSenderOptions negative;
  negative.full_period = -1;
  EXPECT_THROW(MapSender(o, negative), std::invalid_argument);
  MapSenderOptions coarse;
  coarse.encode.log_odds_step = 0.05f;  // above min_change 0.01: every leaf in every delta
  EXPECT_THROW(MapSender(o, coarse), std::invalid_argument);
  coarse.delta.min_change = 0.05f;
  EXPECT_NO_THROW(MapSender(o, coarse));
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
