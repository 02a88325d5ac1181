// Map consensus (Alg. 6 on octree leaves): the difference-form consensus step with the
// `evidence` and `gradient` local steps, against a centralised map.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <tuple>

#include "consensus_test_maps.h"
#include "roam_consensus/map_consensus.h"
#include "roam_consensus/map_discrepancy.h"
#include "roam_consensus/map_objective.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/neighbour_map_buffer.h"
#include "roam_consensus/team_mean_map.h"

namespace roam {
namespace {

/// A team exchanging maps in synchronous rounds: every robot sends its exchanged map,
/// then every robot integrates its neighbours'.
struct Team {
  CommunicationGraph graph;
  SemanticOcTreeOptions map_options;
  std::vector<std::unique_ptr<SemanticOcTree>> own, exchanged;
  std::vector<MapConsensus> consensus;
  SemanticOcTree central{map_options};

  Team(const CommunicationGraph& g, const MapConsensusOptions& options, int stored = 3)
      : graph(g), map_options(test_maps::mapOptions(stored)) {
    for (int i = 0; i < graph.size(); ++i) {
      own.push_back(std::make_unique<SemanticOcTree>(map_options));
      exchanged.push_back(std::make_unique<SemanticOcTree>(map_options));
      consensus.emplace_back(options, map_options, graph, i);
    }
  }
  /// Robot i observes the box; so does the central map.
  void observe(int i, double x0, double y0, double x1, double y1, uint32_t seed) {
    const auto batches = test_maps::observeBox(*own[i], x0, y0, x1, y1, seed);
    test_maps::apply(batches, *own[i]);
    test_maps::apply(batches, central);
  }
  /// One round; returns phi (6.2) of the team maps before it, each edge once.
  double round() {
    for (int i = 0; i < graph.size(); ++i) consensus[i].exchangedMap(*own[i], *exchanged[i]);
    double phi = 0.0;
    for (int i = 0; i < graph.size(); ++i) {
      std::vector<NeighbourMap> n;
      for (int j : graph.neighbours(i)) n.push_back({j, exchanged[j].get()});
      for (const auto& [j, phi_ij] : consensus[i].integrate(*own[i], *exchanged[i], n).discrepancy)
        phi += 0.5 * phi_ij;
    }
    return phi;
  }
  /// The largest |h - h_central| over every robot's team map.
  double errorToCentral() const {
    double worst = 0.0;
    for (int i = 0; i < graph.size(); ++i) {
      SemanticOcTree team(map_options);
      consensus[i].teamMap(*own[i], team);
      worst = std::max(worst, compareMaps(team, central).max_abs);
    }
    return worst;
  }
};

/// A team whose maps go through the real link: MapSender deltas into NeighbourMapBuffers.
/// With `predicted` (the full graph), as roam/Consensus sends them there: after each
/// integration every robot computes the team's mean map of the round from what it holds,
/// and its next delta is against it.
struct LinkedTeam {
  Team team;
  bool predicted;
  std::vector<std::unique_ptr<MapSender>> senders;
  std::vector<std::unique_ptr<NeighbourMapBuffer>> buffers;
  std::vector<std::shared_ptr<const TeamMeanMap>> means;  ///< each robot's own
  size_t bytes = 0;                                       ///< all payloads sent

  LinkedTeam(const CommunicationGraph& g, const MapConsensusOptions& options, int stored = 3, bool predict = false)
      : team(g, options, stored), predicted(predict), means(g.size()) {
    for (int i = 0; i < g.size(); ++i) {
      senders.push_back(std::make_unique<MapSender>(team.map_options));
      buffers.push_back(std::make_unique<NeighbourMapBuffer>(team.map_options));
    }
  }
  /// Every robot sends its exchanged map of `round`; returns the largest message's size.
  size_t send(int round) {
    size_t largest = 0;
    for (int i = 0; i < team.graph.size(); ++i) {
      team.consensus[i].exchangedMap(*team.own[i], *team.exchanged[i]);
      const bool against_mean = means[i] && means[i]->round() + 1 == round;
      const MapMessage m = senders[i]->encode(*team.exchanged[i], against_mean ? means[i].get() : nullptr);
      largest = std::max(largest, m.payload.size());
      bytes += m.payload.size();
      for (int j : team.graph.neighbours(i))
        buffers[j]->receive(i, m.version, round, m.payload.data(), m.payload.size(), m.predicted);
    }
    return largest;
  }
  /// Every robot integrates its neighbours' maps of `round` with the one it sent.
  void integrate(int round) {
    for (int i = 0; i < team.graph.size(); ++i) {
      const std::vector<NeighbourMap> maps = buffers[i]->takeRound(round).maps;
      team.consensus[i].integrate(*team.own[i], senders[i]->receiversCopy(), maps);
      if (!predicted) continue;
      std::vector<const SemanticOcTree*> all(team.graph.size(), nullptr);
      all[i] = &senders[i]->receiversCopy();
      for (const NeighbourMap& m : maps) all[m.robot] = m.map;
      means[i] = std::make_shared<const TeamMeanMap>(round, all, team.map_options);
      buffers[i]->setRoundMean(means[i]);
    }
  }
  /// The largest difference between a robot's map as a neighbour holds it and as the
  /// robot's sender says its receivers hold it.
  double copyError() const {
    double worst = 0.0;
    for (int i = 0; i < team.graph.size(); ++i)
      for (int j : team.graph.neighbours(i))
        worst = std::max(worst, compareMaps(*buffers[j]->map(i), senders[i]->receiversCopy()).max_abs);
    return worst;
  }
};

/// Team::round() hands the exchanged maps over as they are, not through the codec:
/// no log-odds step to leave out (MapConsensusOptions::log_odds_step).
MapConsensusOptions exactMessages(MapConsensusOptions options = MapConsensusOptions()) {
  options.log_odds_step = 0.0f;
  return options;
}

TEST(MapConsensus, EvidenceOnALineOfThreeConvergesToTheCentralisedMap) {
  Team team(CommunicationGraph::make(Topology::kLine, 3), exactMessages());
  for (int i = 0; i < 3; ++i) team.observe(i, 2.0 * i, 0.0, 2.0 * i + 2.0, 2.0, 10 + i);  // disjoint
  const double initial_error = team.errorToCentral();
  EXPECT_GT(initial_error, 1.0);  // before any exchange each robot misses two thirds of the map
  // No new data: phi of (6.2) decreases at every round (down to the resolution of the
  // floats the maps hold, ~1e-10 phi0 here).
  double previous = team.round();
  const double phi0 = previous;
  EXPECT_GT(phi0, 100.0);
  for (int k = 1; k < 450; ++k) {
    const double phi = team.round();
    if (previous > 1e-8 * phi0) {
      ASSERT_LT(phi, previous) << "round " << k;
    }
    previous = phi;
  }
  EXPECT_LT(previous, 1e-9 * phi0);
  EXPECT_LE(team.errorToCentral(), 1e-3);
  EXPECT_EQ(team.consensus[1].iterations(), 450);
}

/// h_0 + the sum of every robot's evidence, clamped: the centralised map where the
/// sequence of Alg. 1 updates never met a clamp (the central tree clamps after each).
std::unique_ptr<SemanticOcTree> summedEvidence(const Team& team) {
  const LogOddsExpansion expansion(team.map_options.palette, team.map_options.num_stored_classes);
  const int K = expansion.numClasses();
  std::vector<float> prior(K), h(K);
  expansion.expand(team.central.prior(), prior.data());
  std::vector<LeafField> fields;
  for (const auto& own : team.own) fields.push_back(expansion.field(*own));
  std::vector<const LeafField*> pointers;
  for (const LeafField& f : fields) pointers.push_back(&f);
  std::vector<LeafAssignment> leaves;
  const float lo = team.central.model().clamp_min, hi = team.central.model().clamp_max;
  forEachPiece(pointers, [&](uint64_t start, uint64_t end, const long* cover) {
    h = prior;
    for (size_t i = 0; i < fields.size(); ++i)
      if (cover[i] >= 0)
        for (int k = 0; k < K; ++k) h[k] += fields[i].values(cover[i])[k] - prior[k];
    for (float& v : h) v = std::clamp(v, lo, hi);
    const SemanticLogOdds s = expansion.truncate(h.data());
    forEachAlignedCube(start, end, [&](uint64_t c, unsigned d) { leaves.push_back({c, static_cast<uint8_t>(d), s}); });
  });
  auto map = std::make_unique<SemanticOcTree>(team.map_options);
  map->assignLeaves(leaves);
  return map;
}

TEST(MapConsensus, EvidenceFollowsDataArrivingDuringConsensus) {
  // Four robots on a ring keep observing, also where the others have been; once the
  // data stop, every team map converges to h_0 + the sum of all their evidence. K_s = K:
  // overlapping evidence can hold more than K_s distinct classes, which a K_s message
  // cannot carry.
  Team team(CommunicationGraph::make(Topology::kRing, 4), exactMessages(), 5);
  uint32_t seed = 50;
  for (int k = 0; k < 120; ++k) {
    if (k % 20 == 0)
      for (int i = 0; i < 4; ++i)
        team.observe(i, 1.2 * i + 0.4 * (k / 20), 0.0, 1.2 * i + 0.4 * (k / 20) + 1.6, 1.6, seed++);
    team.round();
  }
  for (int k = 0; k < 500; ++k) team.round();
  const auto expected = summedEvidence(team);
  for (int i = 0; i < 4; ++i) {
    SemanticOcTree map(team.map_options);
    team.consensus[i].teamMap(*team.own[i], map);
    EXPECT_LE(compareMaps(map, *expected).max_abs, 1e-3) << "robot " << i;
  }
  // The boxes overlap: the sum differs from one robot's map.
  EXPECT_GT(compareMaps(*team.own[0], *expected).max_abs, 1.0);
}

/// max |sum_i s^i - sum_i e^i| over the leaves and classes (K_s = K: the exchanged maps
/// are not truncated): what the corrections y^i added to the team's evidence.
double evidenceSumGap(Team& team) {
  const LogOddsExpansion expansion(team.map_options.palette, team.map_options.num_stored_classes);
  const int K = expansion.numClasses();
  const int robots = team.graph.size();
  std::vector<LeafField> fields;
  for (int i = 0; i < robots; ++i) {
    team.consensus[i].exchangedMap(*team.own[i], *team.exchanged[i]);
    fields.push_back(expansion.field(*team.exchanged[i]));
  }
  for (int i = 0; i < robots; ++i) fields.push_back(expansion.field(*team.own[i]));
  std::vector<const LeafField*> pointers;
  for (const LeafField& f : fields) pointers.push_back(&f);
  std::vector<float> prior(K);
  expansion.expand(team.central.prior(), prior.data());
  double worst = 0.0;
  forEachPiece(pointers, [&](uint64_t, uint64_t, const long* cover) {
    for (int k = 0; k < K; ++k) {
      double gap = 0.0;
      for (int i = 0; i < 2 * robots; ++i)
        if (cover[i] >= 0) gap += (i < robots ? 1.0 : -1.0) * (fields[i].values(cover[i])[k] - prior[k]);
      worst = std::max(worst, std::fabs(gap));
    }
  });
  return worst;
}

TEST(MapConsensus, EvidenceKeepsTheTeamsSumWhenRobotsObserveBetweenSendingAndIntegrating) {
  // Real messages (MapSender deltas that leave out changes up to min_change,
  // NeighbourMapBuffer) in rounds, eps_m = 1, and every robot observing more between
  // sending its map and integrating: the step taken with the sent map keeps the sum of
  // the robots' states at the sum of their evidence; taken with the robot's current
  // state (what it would be without the sent copy) it adds or loses evidence.
  for (const bool with_sent_map : {true, false}) {
    MapConsensusOptions options;
    options.consensus_step = 1.0;
    Team team(CommunicationGraph::make(Topology::kRing, 4), options, 5);
    MapSenderOptions sending;
    sending.delta.min_change = 0.01f;
    std::vector<std::unique_ptr<MapSender>> senders;
    std::vector<std::unique_ptr<NeighbourMapBuffer>> buffers;
    for (int i = 0; i < 4; ++i) {
      senders.push_back(std::make_unique<MapSender>(team.map_options, sending));
      buffers.push_back(std::make_unique<NeighbourMapBuffer>(team.map_options));
    }
    uint32_t seed = 70;
    for (int round = 0; round < 40; ++round) {
      for (int i = 0; i < 4; ++i) {
        team.consensus[i].exchangedMap(*team.own[i], *team.exchanged[i]);
        const MapMessage m = senders[i]->encode(*team.exchanged[i]);
        for (int j : team.graph.neighbours(i)) buffers[j]->receive(i, m.version, round, m.payload.data(), m.payload.size());
      }
      if (round < 20)
        for (int i = 0; i < 4; ++i) team.observe(i, 1.2 * i + 0.2 * round, 0.0, 1.2 * i + 0.2 * round + 1.6, 1.6, seed++);
      for (int i = 0; i < 4; ++i) {
        SemanticOcTree current(team.map_options);
        team.consensus[i].exchangedMap(*team.own[i], current);
        const SemanticOcTree& sent = with_sent_map ? senders[i]->receiversCopy() : current;
        const NeighbourMapBuffer::RoundMaps maps = buffers[i]->takeRound(round);
        ASSERT_EQ(maps.maps.size(), 2u);
        team.consensus[i].integrate(*team.own[i], sent, maps.maps);
      }
    }
    const double gap = evidenceSumGap(team);
    RecordProperty(with_sent_map ? "sum_gap_with_sent_map" : "sum_gap_with_current_state", std::to_string(gap));
    if (with_sent_map)
      EXPECT_LE(gap, 1e-4);
    else
      EXPECT_GT(gap, 0.1);
  }
}

TEST(MapConsensus, EvidenceStopsMovingWhereVoxelsHoldMoreClassesThanMessagesCarry) {
  // Three robots see the same box with different labels: many voxels' summed evidence
  // holds more than K_s = 3 of the 5 classes, and messages carry the 3 largest. Without
  // new data the robots' states must come to rest, so that their deltas (MapSender,
  // min_change 0.01) become empty, instead of moving every such voxel in every round.
  LinkedTeam linked(CommunicationGraph::make(Topology::kFull, 3), MapConsensusOptions());
  for (int i = 0; i < 3; ++i) linked.team.observe(i, 0.0, 0.0, 3.0, 3.0, 90 + i);
  std::vector<size_t> largest;  // per round, the largest message of the three
  for (int round = 0; round < 30; ++round) {
    largest.push_back(linked.send(round));
    linked.integrate(round);
  }
  std::string sizes;
  for (size_t b : largest) sizes += " " + std::to_string(b);
  RecordProperty("largest_message_per_round", sizes);
  const size_t empty_delta = 100;  // a header and no leaves
  for (int round = 10; round < 30; ++round) EXPECT_LT(largest[round], empty_delta) << "round " << round << ":" << sizes;
}

TEST(MapConsensus, RoundedMessagesComeToRestNearTheCentralisedMap) {
  // The messages as roam/Consensus sends them (MapSender's defaults: log-odds to 1/128,
  // min_change 0.01) and MapConsensus's defaults, K_s = K: the robots' deltas become
  // empty once the data stop, and every team map ends within what the rounding and
  // min_change leave out of h_0 + the sum of the evidence (|V| (1.5 step + min_change)).
  LinkedTeam linked(CommunicationGraph::make(Topology::kFull, 3), MapConsensusOptions(), 5);
  Team& team = linked.team;
  uint32_t seed = 400;
  std::vector<size_t> largest;
  for (int round = 0; round < 40; ++round) {
    largest.push_back(linked.send(round));
    if (round < 15)
      for (int i = 0; i < 3; ++i) team.observe(i, 1.0 * i + 0.2 * round, 0.0, 1.0 * i + 0.2 * round + 1.4, 1.4, seed++);
    linked.integrate(round);
  }
  for (int round = 25; round < 40; ++round) EXPECT_LT(largest[round], 100u) << "round " << round;
  const auto expected = summedEvidence(team);
  const MapSenderOptions sending;
  const double bound = 3 * (1.5 * MapConsensusOptions().log_odds_step + sending.delta.min_change);
  for (int i = 0; i < 3; ++i) {
    SemanticOcTree map(team.map_options);
    team.consensus[i].teamMap(*team.own[i], map);
    const double error = compareMaps(map, *expected).max_abs;
    RecordProperty("error_robot" + std::to_string(i), std::to_string(error));
    EXPECT_LE(error, bound) << "robot " << i;
  }
}

TEST(MapConsensus, PredictedDeltasLeaveOutTheRelaysAndEndWhereThePlainOnesDo) {
  // Three robots on the full graph, each mapping its own strip for 15 rounds, then
  // nothing new: the same run with deltas against the last message and against the
  // round's team mean. Every copy a neighbour holds must be the sender's receivers' copy
  // exactly (the means agree float for float), the predicted run must send far less (a
  // robot's delta no longer repeats what its neighbours sent the round before), and both
  // must come to rest at the same team maps. K_s = K: within what the rounding and
  // min_change leave out of h_0 + the sum of the evidence; K_s = 3 of 5 classes (the
  // truncation loses the weakest classes' differences): far closer to each other than
  // to that sum.
  for (const int stored : {3, 5}) {
    SCOPED_TRACE("K_s " + std::to_string(stored));
    const CommunicationGraph full = CommunicationGraph::make(Topology::kFull, 3);
    LinkedTeam plain(full, MapConsensusOptions(), stored), predicted(full, MapConsensusOptions(), stored, true);
    size_t relays_plain = 0, relays_predicted = 0, resting = 0;
    for (int round = 0; round < 40; ++round) {
      const size_t largest_plain = plain.send(round), largest = predicted.send(round);
      ASSERT_EQ(predicted.copyError(), 0.0) << "round " << round;
      // Round 16: the last evidence (observed in round 14) went out in round 15 and was
      // integrated; what is left to send is the step's relay of it.
      if (round == 16) std::tie(relays_plain, relays_predicted) = std::make_pair(largest_plain, largest);
      if (round >= 25) resting = std::max(resting, largest);
      if (round < 15)
        for (LinkedTeam* t : {&plain, &predicted})
          for (int i = 0; i < 3; ++i)
            t->team.observe(i, 1.0 * i + 0.2 * round, 0.0, 1.0 * i + 0.2 * round + 1.4, 1.4, 400 + 3 * round + i);
      plain.integrate(round);
      predicted.integrate(round);
    }
    RecordProperty("bytes_plain_ks" + std::to_string(stored), std::to_string(plain.bytes));
    RecordProperty("bytes_predicted_ks" + std::to_string(stored), std::to_string(predicted.bytes));
    EXPECT_LT(predicted.bytes, 0.7 * plain.bytes);
    EXPECT_GT(relays_plain, 1000u);
    EXPECT_LT(relays_predicted, 100u);
    EXPECT_LT(resting, 100u);
    const MapSenderOptions sending;
    const double band = 3 * (1.5 * MapConsensusOptions().log_odds_step + sending.delta.min_change);
    const auto central = summedEvidence(plain.team);
    for (int i = 0; i < 3; ++i) {
      SemanticOcTree a(plain.team.map_options), b(plain.team.map_options);
      plain.team.consensus[i].teamMap(*plain.team.own[i], a);
      predicted.team.consensus[i].teamMap(*predicted.team.own[i], b);
      if (stored == 5) {
        EXPECT_LE(compareMaps(a, b).max_abs, 2 * band) << "robot " << i;
        EXPECT_LE(compareMaps(b, *central).max_abs, band) << "robot " << i;
      } else {
        EXPECT_LT(compareMaps(a, b).squared, 0.01 * compareMaps(a, *central).squared) << "robot " << i;
        EXPECT_LT(compareMaps(b, *central).squared, 1.01 * compareMaps(a, *central).squared) << "robot " << i;
      }
    }
  }
}

TEST(MapConsensus, PhiIsTheDiscrepancyOfTheClampedTeamMaps) {
  // phi (6.2) between the team maps the robots plan on (teamMap: h_0 + |V| s, clamped).
  // Where all three robots saw a box many times its team map sits at the clamps, and
  // robot 0's new sightings there move its state but hardly its team map; on ground only
  // robot 0 knows they move both. Brute force: A_01 sum |h^1 - h^0|^2 over teamMap()
  // before the step, which must be well below the unclamped |V|^2 A_01 sum |s^1 - s^0|^2
  // of the exchanged maps.
  Team team(CommunicationGraph::make(Topology::kFull, 3), exactMessages(), 5);
  for (int i = 0; i < 3; ++i)
    for (int repeat = 0; repeat < 3; ++repeat) team.observe(i, 0.0, 0.0, 2.0, 2.0, 30 + i);
  team.round();
  EXPECT_LT(team.round(), 1e-6);  // eps_m = 1 on a full graph: one round agrees
  team.observe(0, 0.0, 0.0, 2.0, 2.0, 40);
  team.observe(0, 2.0, 0.0, 2.6, 2.0, 41);

  std::vector<std::unique_ptr<SemanticOcTree>> maps;
  for (int i = 0; i < 2; ++i) {
    maps.push_back(std::make_unique<SemanticOcTree>(team.map_options));
    team.consensus[i].teamMap(*team.own[i], *maps.back());
  }
  for (int i = 0; i < 3; ++i) team.consensus[i].exchangedMap(*team.own[i], *team.exchanged[i]);
  const double weight = team.graph.weight(0, 1);
  const double expected = weight * compareMaps(*maps[1], *maps[0]).squared;
  const double unclamped = weight * 9.0 * compareMaps(*team.exchanged[1], *team.exchanged[0]).squared;
  const MapIntegration step = team.consensus[0].integrate(
      *team.own[0], *team.exchanged[0], {{1, team.exchanged[1].get()}, {2, team.exchanged[2].get()}});
  double phi_01 = -1.0;
  for (const auto& [j, phi] : step.discrepancy)
    if (j == 1) phi_01 = phi;
  RecordProperty("phi_01", std::to_string(phi_01));
  RecordProperty("unclamped_phi_01", std::to_string(unclamped));
  EXPECT_GT(expected, 1.0);
  EXPECT_NEAR(phi_01, expected, 1e-4 * expected);
  EXPECT_LT(expected, 0.5 * unclamped);
}

TEST(MapConsensus, DefaultEvidenceIsExactWhereGradientAveragesTheRobotsMaps) {
  // The measurement behind the default local step (README): after the same rounds,
  // `evidence` holds the centralised map, `gradient` the robots' average (each voxel
  // known to one robot of three is pulled two thirds of the way back to h_0).
  MapConsensusOptions gradient = exactMessages();
  gradient.local_step = MapLocalStep::kGradient;
  Team evidence_team(CommunicationGraph::make(Topology::kFull, 3), exactMessages());
  Team gradient_team(CommunicationGraph::make(Topology::kFull, 3), gradient);
  for (Team* t : {&evidence_team, &gradient_team})
    for (int i = 0; i < 3; ++i) t->observe(i, 2.0 * i, 0.0, 2.0 * i + 2.0, 2.0, 20 + i);
  for (int k = 0; k < 300; ++k) {
    evidence_team.round();
    gradient_team.round();
  }
  const double evidence_error = evidence_team.errorToCentral(), gradient_error = gradient_team.errorToCentral();
  RecordProperty("evidence_max_error", std::to_string(evidence_error));
  RecordProperty("gradient_max_error", std::to_string(gradient_error));
  EXPECT_LE(evidence_error, 1e-3);
  EXPECT_GT(gradient_error, 1.0);
}

TEST(MapObjective, GradientOfMinusKlMatchesFiniteDifferences) {
  // Alg. 6 lines 6-9 are the gradient of f^i (6.15).
  std::mt19937 rng(4);
  std::normal_distribution<float> g(0.0f, 2.0f);
  for (int trial = 0; trial < 20; ++trial) {
    float h[5], log_q[5];
    for (int k = 0; k < 5; ++k) {
      h[k] = g(rng);
      log_q[k] = g(rng);
    }
    double gradient[5], sigma[5];
    mapObjectiveGradient(h, log_q, 5, gradient, sigma);
    for (int k = 0; k < 5; ++k) {
      float up[5], down[5];
      std::copy(h, h + 5, up);
      std::copy(h, h + 5, down);
      up[k] += 1e-2f;
      down[k] -= 1e-2f;
      const double numeric = (mapObjective(up, log_q, 5) - mapObjective(down, log_q, 5)) / 2e-2;
      EXPECT_NEAR(gradient[k], numeric, 2e-4) << "class " << k;
    }
    EXPECT_LE(mapObjective(h, log_q, 5), 1e-12);  // -KL
    EXPECT_NEAR(mapObjective(log_q, log_q, 5), 0.0, 1e-6);
  }
}

TEST(MapConsensus, GradientAgreesAndClimbsTowardsTheMeanOfTheRobotsLogOdds) {
  // With f^i = -KL(sigma(h) || sigma(h_own^i)) the consensus optimum of (6.15) is the
  // mean of the own maps' log-odds. alpha_m = 1 / (k + 1) gets there slowly: the early
  // large steps move the robots' mean, and a class of probability sigma_k corrects by
  // about sigma_k alpha per step (measured: 0.51 after 100 rounds, 0.29 after 3000).
  MapConsensusOptions options = exactMessages();
  options.local_step = MapLocalStep::kGradient;
  options.consensus_step = 0.1;  // Alg. 6 as printed, with Table 6.1's eps_m
  Team team(CommunicationGraph::make(Topology::kFull, 2), options, 5);  // K_s = K: the mean fits a message
  team.observe(0, 0.0, 0.0, 1.6, 1.6, 31);
  team.observe(1, 0.0, 0.0, 1.6, 1.6, 32);  // the same voxels, other observations
  const LogOddsExpansion expansion(team.map_options.palette, 5);
  const LeafField a = expansion.field(*team.own[0]), b = expansion.field(*team.own[1]);
  const auto errors = [&] {
    std::pair<double, double> worst{0.0, 0.0};  // to the mean, between the robots
    SemanticOcTree m0(team.map_options), m1(team.map_options);
    team.consensus[0].exchangedMap(*team.own[0], m0);
    team.consensus[1].exchangedMap(*team.own[1], m1);
    const LeafField h0 = expansion.field(m0), h1 = expansion.field(m1);
    forEachPiece({&a, &b, &h0, &h1}, [&](uint64_t, uint64_t, const long* c) {
      for (int k = 0; k < 5; ++k) {
        const double mean = 0.5 * (a.values(c[0])[k] + b.values(c[1])[k]);
        worst.first = std::max(worst.first, std::fabs(h0.values(c[2])[k] - mean));
        worst.second = std::max(worst.second, std::fabs(static_cast<double>(h0.values(c[2])[k]) - h1.values(c[3])[k]));
      }
    });
    return worst;
  };
  for (int k = 0; k < 100; ++k) team.round();
  const auto early = errors();
  for (int k = 100; k < 3000; ++k) team.round();
  const auto late = errors();
  EXPECT_LT(late.first, early.first);
  EXPECT_LT(late.first, 0.35);
  EXPECT_LT(late.second, 0.01);
  EXPECT_LT(late.second, 0.1 * early.second);
}

TEST(MapConsensus, UnknownSpaceOfANeighbourIsThePrior) {
  // One robot knows a voxel, its neighbour does not: one `gradient` step without the
  // local pull (alpha = 0) moves it by eps A_ij (h_0 - h), the difference form with the
  // neighbour's unknown space at h_0 -- not towards "nothing" and not by adding.
  MapConsensusOptions options;
  options.local_step = MapLocalStep::kGradient;
  options.gradient_step = 0.0;
  options.consensus_step = 0.5;
  const CommunicationGraph graph = CommunicationGraph::make(Topology::kFull, 2);
  MapConsensus robot(options, test_maps::mapOptions(), graph, 0);
  SemanticOcTree own(test_maps::mapOptions()), neighbour(test_maps::mapOptions()), out(test_maps::mapOptions());
  const octomap::OcTreeKey key = own.coordToKey(0.1, 0.1, 0.1), other = own.coordToKey(3.1, 0.1, 0.1);
  own.integrateHit(key, 2);
  neighbour.integrateHit(other, 4);
  robot.integrate(own, own, {{1, &neighbour}});  // it sent its own map (no state yet)
  robot.exchangedMap(own, out);
  const LogOddsExpansion expansion(test_maps::mapOptions().palette, 3);
  float h[5], h0[5], mixed[5];
  expansion.expand(own.search(key)->semantics(), h);
  expansion.expand(own.prior(), h0);
  expansion.expand(out.search(key)->semantics(), mixed);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(mixed[k], h[k] + 0.5 * 0.5 * (h0[k] - h[k]), 1e-5);
  // And the voxel only the neighbour knows starts at h_0 here.
  float theirs[5];
  expansion.expand(neighbour.search(other)->semantics(), theirs);
  expansion.expand(out.search(other)->semantics(), mixed);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(mixed[k], h0[k] + 0.25 * (theirs[k] - h0[k]), 1e-5);
}

TEST(MapConsensus, RefusesStrangersAndOtherMaps) {
  const CommunicationGraph line = CommunicationGraph::make(Topology::kLine, 3);
  MapConsensus robot(MapConsensusOptions(), test_maps::mapOptions(), line, 0);
  SemanticOcTree own(test_maps::mapOptions()), map(test_maps::mapOptions());
  EXPECT_THROW(robot.integrate(own, own, {{2, &map}}), std::invalid_argument);  // not a neighbour
  EXPECT_THROW(robot.integrate(own, own, {{1, &map}, {1, &map}}), std::invalid_argument);
  SemanticOcTreeOptions other = test_maps::mapOptions();
  other.num_stored_classes = 2;
  SemanticOcTree wrong(other);
  EXPECT_THROW(robot.integrate(own, own, {{1, &wrong}}), std::invalid_argument);
  EXPECT_THROW(robot.integrate(own, wrong, {}), std::invalid_argument);
  EXPECT_THROW(robot.teamMap(own, wrong), std::invalid_argument);
  SemanticOcTreeOptions other_prior = test_maps::mapOptions();  // h_0 fills unknown space
  other_prior.sensor_model.prior_occupancy = 0.3;
  const SemanticOcTree unlike(other_prior);
  EXPECT_THROW(robot.integrate(own, own, {{1, &unlike}}), std::invalid_argument);
  EXPECT_THROW(compareMaps(own, unlike), std::invalid_argument);
  MapConsensusOptions bad;
  bad.consensus_step = 1.5;
  EXPECT_THROW(MapConsensus(bad, test_maps::mapOptions(), line, 0), std::invalid_argument);
  bad.consensus_step = 1.0;
  bad.log_odds_step = -0.01f;
  EXPECT_THROW(MapConsensus(bad, test_maps::mapOptions(), line, 0), std::invalid_argument);
  EXPECT_THROW(MapConsensus(MapConsensusOptions(), test_maps::mapOptions(), line, 3), std::invalid_argument);
  EXPECT_EQ(mapLocalStepFromString("gradient"), MapLocalStep::kGradient);
  EXPECT_THROW(mapLocalStepFromString("sum"), std::invalid_argument);
}

}  // namespace
}  // namespace roam
