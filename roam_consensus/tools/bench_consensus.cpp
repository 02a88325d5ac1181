// bench_consensus: what ROAM's consensus costs a robot, on a synthetic 50 x 50 m area at
// 0.2 m (ground, free air up to 2 m, buildings and objects; each 1 m patch seen 1-4
// times, so free space prunes only in part). Robot 0 has seen x < 10 m, robot 1 x > -10 m.
// Prints `name: value` lines:
//   own_leaves, neighbour_leaves      leaves of the two robots' own maps
//   full_message_bytes, encode_ms     robot 1's exchanged map as one full MapSender message
//   receive_ms                        decode + apply it into robot 0's NeighbourMapBuffer
//   map_integrate_ms                  robot 0's MapConsensus::integrate with it (Alg. 6 on
//                                     the union of the leaves, `evidence`)
//   team_map_ms, exchanged_map_ms     writing robot 0's team map / its exchanged map
//   delta_message_bytes               robot 0's next message after that integration (the
//                                     consensus step moved every leaf it shares)
//   state_cubes, state_mb             robot 0's consensus state
//   delta_bytes_per_round_eps_E       robot 0's messages in 15 rounds of the two robots from
//                                     their own maps, no new data, eps_m = E (they shrink as
//                                     the robots agree), and quiet_from_round_eps_E, the
//                                     round from which both send < 1 % of their first
//   map_error_evidence / _gradient    max |h - h_central| of the team maps of 3 robots on a
//                                     line with disjoint 4 x 4 m areas after 300 rounds
//   map_error_in_rounds_eps_E         the same for `evidence` with eps_m = E, and
//   map_error_free_running_eps_E      with the robots taking turns, each pairing its
//                                     current state with the neighbours' newest maps
//   frontier_plan_ms                  Alg. 7 line 1 for 6 robots on robot 0's map
//   plan_first_iter_ms                one Alg. 7 iteration of robot 0 (6 robots, T = 5,
//                                     5 neighbour plans, Exp-2D viewpoint objective with
//                                     xi_max = 16 m) on a cold information cache
//   plan_iter_ms                      the same, mean of iterations 2-20 (warm cache)
//   plan_negotiation_ms               an iteration without the viewpoint objective:
//                                     consensus (line 5), overlap (11-16), update (19)
// and whether the targets (plan_iter_ms <= 5) are met.
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>

#include "roam_consensus/frontier_team_plan.h"
#include "roam_consensus/map_consensus.h"
#include "roam_consensus/map_discrepancy.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/neighbour_map_buffer.h"
#include "roam_consensus/team_plan_consensus.h"
#include "roam_consensus/viewpoint_gradient.h"
#include "semantic_octomap/morton.h"

namespace {

using namespace roam;

enum Class : uint16_t { kGround = 1, kWall = 2, kObject = 3, kTree = 4, kCar = 5 };

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

SemanticOcTreeOptions mapOptions() {
  SemanticOcTreeOptions o;
  o.resolution = 0.2;
  o.palette = ClassPalette({{kGround, "ground", {}},
                            {kWall, "wall", {}},
                            {kObject, "object", {}},
                            {kTree, "tree", {}},
                            {kCar, "car", {}}});
  return o;
}

struct Box {
  double x0, y0, x1, y1, height;
  uint16_t label;
};

/// The world: buildings, cars and trees on open ground.
std::vector<Box> world(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Box> boxes;
  for (int i = 0; i < 40; ++i) {
    const double x = -24.0 + 46.0 * u(rng), y = -24.0 + 46.0 * u(rng);
    const int kind = i % 4;
    const double w = kind == 0 ? 3.0 + 4.0 * u(rng) : kind == 1 ? 1.8 : 0.6;
    const double h = kind == 0 ? 2.0 + 3.0 * u(rng) : kind == 1 ? 4.0 : 0.6;
    const Class label = kind == 0 ? kWall : kind == 1 ? kCar : kind == 2 ? kTree : kObject;
    boxes.push_back({x, y, x + w, y + h, kind == 0 ? 2.0 : 1.5, label});
  }
  return boxes;
}

/// A robot's map of the world over x in [x0, x1): every voxel of the ground and the air
/// up to 2 m (or of a box) seen as often as its 1 m patch says.
void observe(SemanticOcTree& tree, const std::vector<Box>& boxes, double x0, double x1, double y0, double y1,
             uint32_t seed) {
  std::mt19937 rng(seed);
  const double r = tree.getResolution();
  std::vector<std::vector<VoxelObservation>> rounds(4);
  const int columns = static_cast<int>(std::ceil((x1 - x0) / 1.0)), rows = static_cast<int>(std::ceil((y1 - y0) / 1.0));
  std::vector<int> sightings(static_cast<size_t>(columns) * rows);
  for (int& s : sightings) s = 1 + static_cast<int>(rng() % 4);
  for (double x = x0 + r / 2; x < x1; x += r)
    for (double y = y0 + r / 2; y < y1; y += r) {
      const int n = sightings[static_cast<size_t>((y - y0) / 1.0) * columns + static_cast<size_t>((x - x0) / 1.0)];
      const Box* inside = nullptr;
      for (const Box& b : boxes)
        if (x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1) inside = &b;
      for (double z = -r / 2; z < 2.0; z += r) {
        uint16_t label = z < 0.0 ? static_cast<uint16_t>(kGround) : kFreeClassId;
        if (inside && z > 0.0) {
          if (z >= inside->height) continue;  // above an obstacle: in its shadow, not seen
          label = inside->label;
        }
        const uint64_t morton = mortonCode(tree.coordToKey(x, y, z));
        for (int i = 0; i < n; ++i) rounds[i].push_back({morton, label, false, {}});
      }
    }
  for (auto& batch : rounds) tree.integrateObservations(batch);
}

template <class F>
double timed(F&& f) {
  const double t0 = now();
  f();
  return 1e3 * (now() - t0);
}

/// Robots 0 and 1 (full topology) start apart, then send and integrate in rounds with
/// no new data and no periodic full map; prints the bytes of robot 0's message per
/// round and the round from which both send less than 1 % of their first message.
void deltaBytesPerRound(const SemanticOcTree& own, const SemanticOcTree& neighbour, double eps) {
  const CommunicationGraph pair = CommunicationGraph::make(Topology::kFull, 2);
  MapConsensusOptions options;
  options.consensus_step = eps;
  MapConsensus robot0(options, mapOptions(), pair, 0), robot1(options, mapOptions(), pair, 1);
  MapSenderOptions sending;
  sending.full_period = 1000;
  MapSender s0(mapOptions(), sending), s1(mapOptions(), sending);
  NeighbourMapBuffer b0(mapOptions()), b1(mapOptions());
  SemanticOcTree exchanged0(mapOptions()), exchanged1(mapOptions());
  std::printf("delta_bytes_per_round_eps_%.1f:", eps);
  size_t first = 0;
  int quiet_from = -1;
  for (int round = 1; round <= 15; ++round) {
    robot0.exchangedMap(own, exchanged0);
    robot1.exchangedMap(neighbour, exchanged1);
    const MapMessage m0 = s0.encode(exchanged0), m1 = s1.encode(exchanged1);
    b1.receive(0, m0.version, round, m0.payload.data(), m0.payload.size());
    b0.receive(1, m1.version, round, m1.payload.data(), m1.payload.size());
    robot0.integrate(own, s0.receiversCopy(), b0.takeRound(round).maps);
    robot1.integrate(neighbour, s1.receiversCopy(), b1.takeRound(round).maps);
    const size_t larger = std::max(m0.payload.size(), m1.payload.size());
    if (round == 1) first = larger;
    if (larger >= first / 100) quiet_from = -1;
    else if (quiet_from < 0) quiet_from = round;
    std::printf(" %zu", m0.payload.size());
  }
  std::printf("\nquiet_from_round_eps_%.1f: %d\n", eps, quiet_from);
}

/// max |h - h_central| of the team maps of 3 robots on a line after 300 rounds. In
/// rounds every robot integrates the maps its neighbours sent for the round with the one
/// it sent itself; `free_running`: the robots take turns (timers out of step), each
/// pairing its current state with its neighbours' newest maps.
double teamMapError(const MapConsensusOptions& options, bool free_running, const std::vector<Box>& boxes) {
  const CommunicationGraph line = CommunicationGraph::make(Topology::kLine, 3);
  std::vector<std::unique_ptr<SemanticOcTree>> own, exchanged;
  std::vector<MapConsensus> consensus;
  SemanticOcTree central(mapOptions());
  for (int i = 0; i < 3; ++i) {
    own.push_back(std::make_unique<SemanticOcTree>(mapOptions()));
    exchanged.push_back(std::make_unique<SemanticOcTree>(mapOptions()));
    consensus.emplace_back(options, mapOptions(), line, i);
    observe(*own[i], boxes, -6.0 + 4.0 * i, -2.0 + 4.0 * i, -2.0, 2.0, 100 + i);
    observe(central, boxes, -6.0 + 4.0 * i, -2.0 + 4.0 * i, -2.0, 2.0, 100 + i);
  }
  const auto integrate = [&](int i) {
    std::vector<NeighbourMap> n;
    for (int j : line.neighbours(i)) n.push_back({j, exchanged[j].get()});
    consensus[i].integrate(*own[i], *exchanged[i], n);
  };
  for (int k = 0; k < 300; ++k) {
    if (free_running) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) consensus[j].exchangedMap(*own[j], *exchanged[j]);
        integrate(i);
      }
    } else {
      for (int i = 0; i < 3; ++i) consensus[i].exchangedMap(*own[i], *exchanged[i]);
      for (int i = 0; i < 3; ++i) integrate(i);
    }
  }
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    SemanticOcTree team(mapOptions());
    consensus[i].teamMap(*own[i], team);
    worst = std::max(worst, compareMaps(team, central).max_abs);
  }
  return worst;
}

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

int main() {
  const std::vector<Box> boxes = world(1);
  SemanticOcTree own(mapOptions()), neighbour(mapOptions());
  observe(own, boxes, -25.0, 10.0, -25.0, 25.0, 2);
  observe(neighbour, boxes, -10.0, 25.0, -25.0, 25.0, 3);
  std::printf("own_leaves: %zu\nneighbour_leaves: %zu\n", own.getNumLeafNodes(), neighbour.getNumLeafNodes());

  // --- Map consensus: robot 1's map reaches robot 0 and is integrated (every t_m^int).
  const CommunicationGraph pair = CommunicationGraph::make(Topology::kFull, 2);
  MapConsensus robot0(MapConsensusOptions(), mapOptions(), pair, 0), robot1(MapConsensusOptions(), mapOptions(), pair, 1);
  SemanticOcTree exchanged1(mapOptions()), exchanged0(mapOptions()), team0(mapOptions());
  robot1.integrate(neighbour, neighbour, {});
  const double exchanged_ms = timed([&] { robot1.exchangedMap(neighbour, exchanged1); });
  MapSender sender1(mapOptions()), sender0(mapOptions());
  MapMessage message;
  const double encode_ms = timed([&] { message = sender1.encode(exchanged1); });
  NeighbourMapBuffer buffer0(mapOptions());
  const double receive_ms =
      timed([&] { buffer0.receive(1, message.version, 1, message.payload.data(), message.payload.size()); });
  robot0.exchangedMap(own, exchanged0);
  sender0.encode(exchanged0);  // the full first message
  MapIntegration integration;
  const double integrate_ms =
      timed([&] { integration = robot0.integrate(own, sender0.receiversCopy(), buffer0.takeRound(1).maps); });
  const double team_ms = timed([&] { robot0.teamMap(own, team0); });
  robot0.exchangedMap(own, exchanged0);
  const MapMessage delta = sender0.encode(exchanged0);
  std::printf("full_message_bytes: %zu\nencode_ms: %.1f\nreceive_ms: %.1f\n", message.payload.size(), encode_ms, receive_ms);
  std::printf("map_integrate_ms: %.1f\nteam_map_ms: %.1f\nexchanged_map_ms: %.1f\n", integrate_ms, team_ms, exchanged_ms);
  std::printf("delta_message_bytes: %zu\n", delta.payload.size());
  std::printf("state_cubes: %zu\nstate_mb: %.1f\n", robot0.state().size(), robot0.state().memoryBytes() / 1048576.0);
  for (const double eps : {0.1, 0.5, 1.0}) deltaBytesPerRound(own, neighbour, eps);

  // --- Which local step: distance to the centralised map; and why rounds.
  MapConsensusOptions gradient;
  gradient.local_step = MapLocalStep::kGradient;
  std::printf("map_error_evidence: %.2e\n", teamMapError(MapConsensusOptions(), false, boxes));
  std::printf("map_error_gradient: %.2f\n", teamMapError(gradient, false, boxes));
  for (const double eps : {0.1, 1.0}) {
    MapConsensusOptions options;
    options.consensus_step = eps;
    std::printf("map_error_in_rounds_eps_%.1f: %.2e\nmap_error_free_running_eps_%.1f: %.2f\n", eps,
                teamMapError(options, false, boxes), eps, teamMapError(options, true, boxes));
  }

  // --- Team planning: robot 0 of six (full topology), T = 5, on its own map.
  GridProjectionOptions band;
  band.traversable_classes = {kGround};
  const OccupancyGrid2D grid = projectToGrid(own, band);
  ViewpointOptimizerOptions viewpoint_options = teamViewpointOptions();
  viewpoint_options.information.band = band;
  ViewpointOptimizer optimizer(viewpoint_options);
  optimizer.prepare(own, grid);
  const std::vector<Eigen::Isometry3d> team{planar(-20.0, -20.0, 0.0), planar(-20.0, 20.0, 0.0), planar(0.0, -15.0, 1.0),
                                            planar(0.0, 15.0, -1.0), planar(5.0, 0.0, 3.0), planar(-10.0, 0.0, 0.5)};
  ExplorationOptions exploration;
  exploration.objective = ExplorationObjective::kFrontier;
  TeamPlan initial;
  const double frontier_ms = timed([&] {
    initial = frontierTeamPlan(own, grid, team, viewpoint_options.information.pattern, exploration, 5);
  });
  const CommunicationGraph full = CommunicationGraph::make(Topology::kFull, 6);
  TeamPlanOptions plan_options;
  TeamPlanConsensus planner(plan_options, full, 0, 5), negotiation(plan_options, full, 0, 5);
  planner.start(1, initial);
  negotiation.start(1, initial);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TeamPlan> theirs(6, initial);
  for (TeamPlan& p : theirs)
    for (Eigen::Isometry3d& X : p.poses()) X = X * planar(0.5 * u(rng), 0.5 * u(rng), 0.1 * u(rng));
  const TrajectoryGradient objective = viewpointGradient(optimizer);
  const TrajectoryGradient none = [](const std::vector<Eigen::Isometry3d>& poses) {
    return std::vector<se3::Vector6d>(poses.size(), se3::Vector6d::Zero());
  };
  double first_ms = 0.0, warm_ms = 0.0, negotiation_ms = 0.0;
  for (int k = 0; k < plan_options.iterations; ++k) {
    for (int j = 1; j < 6; ++j) {
      planner.receive(j, 1, theirs[j]);
      negotiation.receive(j, 1, theirs[j]);
    }
    const double ms = timed([&] { planner.iterate(objective); });
    (k == 0 ? first_ms : warm_ms) += ms;
    negotiation_ms += timed([&] { negotiation.iterate(none); });
  }
  warm_ms /= plan_options.iterations - 1;
  negotiation_ms /= plan_options.iterations;
  std::printf("frontier_plan_ms: %.1f\nplan_first_iter_ms: %.1f\nplan_iter_ms: %.2f\nplan_negotiation_ms: %.3f\n",
              frontier_ms, first_ms, warm_ms, negotiation_ms);
  std::printf("target plan_iter_ms <= 5: %s\n", warm_ms <= 5.0 ? "met" : "missed");
  std::printf("target plan_negotiation_ms <= 5: %s\n", negotiation_ms <= 5.0 ? "met" : "missed");
  return 0;
}
