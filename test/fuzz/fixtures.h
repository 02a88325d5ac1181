// What the fuzz targets share with make_seeds.cpp, which writes their seeds: small
// maps, and the team whose robot 0 the consensus targets (map_delta, team_messages)
// are, hearing robot 1. The seeds are robot 1's messages to it.
#ifndef ROAM_FUZZ_FIXTURES_H
#define ROAM_FUZZ_FIXTURES_H

#include <ros/serialization.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "roam_consensus/message_gate.h"
#include "roam_consensus/ros/consensus_params.h"
#include "roam_consensus/team_plan.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam::fuzz {

/// A map of `num_classes` classes that has seen `hits` cells along a row (and the
/// free cells beside them); more hits extend the same row.
inline std::unique_ptr<SemanticOcTree> makeTree(int num_classes, int num_stored, double resolution, int hits) {
  SemanticOcTreeOptions options;
  options.resolution = resolution;
  options.num_stored_classes = num_stored;
  std::vector<SemanticClass> classes;
  for (int i = 1; i <= num_classes; ++i) classes.push_back({static_cast<uint16_t>(i), "c" + std::to_string(i), {9, 9, 9}});
  options.palette = ClassPalette(classes);
  auto tree = std::make_unique<SemanticOcTree>(options);
  for (int i = 0; i < hits; ++i) {
    const double x = 0.3 * i, y = 0.1 * (i % 3), z = 0.2 * (i % 2);
    tree->integrateHit(tree->coordToKey(x, y, z), static_cast<uint16_t>(1 + i % num_classes));
    tree->integrateMiss(tree->coordToKey(x, y + 0.5, z));
  }
  return tree;
}

/// roam/Consensus with its defaults (Table 6.1: full graph, T = 5) in a team of three.
inline const ConsensusNodeOptions& teamNode() {
  static const ConsensusNodeOptions node = [] {
    ConsensusNodeOptions n;
    n.robots = {"robot0", "robot1", "robot2"};
    n.robot_id = n.robots[0];
    n.self = 0;
    return n;
  }();
  return node;
}
constexpr int kPeer = 1;  ///< the robot whose topics the messages come on
inline CommunicationGraph teamGraph() {
  return CommunicationGraph::make(teamNode().topology, static_cast<int>(teamNode().robots.size()));
}

/// roam/Consensus's first step for every peer message (receive()): the MessageGate
/// for `msg` on robot 1's topic. The sender's team index, or nullopt (dropped).
template <class M>
std::optional<int> admitFromPeer(const M& msg, size_t limit) {
  const ConsensusNodeOptions& node = teamNode();
  MessageGate gate(node.robots, node.self);
  return gate.admit(node.robots[kPeer], msg.robot_id, ros::serialization::serializationLength(msg), limit);
}

/// The team's maps: robot 0's own observations, and robot 1's map, of which robot 0
/// holds version 1 (MapSender's first message, a full map) when a message arrives.
inline std::unique_ptr<SemanticOcTree> ownMap() { return makeTree(3, 2, 0.2, 9); }
inline std::unique_ptr<SemanticOcTree> peerMap() { return makeTree(3, 2, 0.2, 6); }

/// team_messages: the first byte of an input, which message the rest is.
constexpr uint8_t kPlanTag = 0, kLedgerTag = 1;

/// The planning round running at robot 0 when a plan arrives, and its plan: robot l's
/// T poses along a row 2 m to the side of robot l - 1's.
constexpr uint64_t kRound = 1;
inline TeamPlan initialPlan() {
  TeamPlan plan(static_cast<int>(teamNode().robots.size()), teamNode().horizon);
  for (int l = 0; l < plan.robots(); ++l)
    for (int tau = 0; tau < plan.horizon(); ++tau) plan.pose(l, tau).translation() << 1.0 * tau, 2.0 * l, 0.0;
  return plan;
}

}  // namespace roam::fuzz

#endif
