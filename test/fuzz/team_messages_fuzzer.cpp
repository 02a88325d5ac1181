// libFuzzer target: a peer's plan or ledger message as roam/Consensus takes it in. The
// first byte selects what the rest is, serialized: kPlanTag a roam/TeamPlanMessage
// (onPeerPlan: the message gate, planFromMsg -- the nodelet's frame check aside --,
// TeamPlanConsensus::receive during round kRound, then the next iteration of Alg. 7),
// anything else a roam/LedgerMessage (onPeerLedger: the gate, ledgerFromMsg,
// Ledger::merge, then the ledger's next update and publication). A message the gate
// admits is either refused with std::runtime_error or used, without a crash, a
// sanitizer report or another exception. Built and run by scripts/fuzz.
#include <roam/LedgerMessage.h>
#include <roam/TeamPlanMessage.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fixtures.h"
#include "roam_consensus/ledger.h"
#include "roam_consensus/ros/consensus_messages.h"
#include "roam_consensus/team_plan_consensus.h"
#include "ros_bytes.h"

namespace {

void receivePlan(const uint8_t* data, size_t size) {
  roam::TeamPlanMessage msg;
  if (!roam::fuzz::fromBytes(data, size, msg)) return;
  const roam::ConsensusNodeOptions& node = roam::fuzz::teamNode();
  const std::optional<int> sender = roam::fuzz::admitFromPeer(msg, node.max_message_bytes);
  if (!sender) return;
  roam::TeamPlanConsensus planner(node.plan, roam::fuzz::teamGraph(), node.self, node.horizon);
  planner.start(roam::fuzz::kRound, roam::fuzz::initialPlan());
  try {
    planner.receive(*sender, msg.round, roam::planFromMsg(msg, static_cast<int>(node.robots.size()), node.horizon));
  } catch (const std::runtime_error&) {
    return;
  }
  // The own objective (viewpointGradient on the team map, ssmi_planner) is not this
  // target's: a zero gradient leaves the consensus step and the FoV overlap.
  planner.iterate([](const std::vector<Eigen::Isometry3d>& poses) {
    return std::vector<roam::se3::Vector6d>(poses.size(), roam::se3::Vector6d::Zero());
  });
}

void receiveLedger(const uint8_t* data, size_t size) {
  roam::LedgerMessage msg;
  if (!roam::fuzz::fromBytes(data, size, msg)) return;
  const roam::ConsensusNodeOptions& node = roam::fuzz::teamNode();
  const std::optional<int> sender = roam::fuzz::admitFromPeer(msg, node.max_message_bytes);
  if (!sender) return;
  const int robots = static_cast<int>(node.robots.size());
  // Robot 0 (epoch 1) started at 0 s, the ledger arrives at 1 s, the next t_p^pub at 2 s.
  roam::Ledger ledger(node.ledger, robots, node.self, 1, 0.0);
  try {
    ledger.merge(roam::ledgerFromMsg(msg, robots), 1.0);
  } catch (const std::runtime_error&) {
    return;
  }
  ledger.update(true, 2.0);
  ledger.participants(2.0);
  ledger.publish();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  if (data[0] == roam::fuzz::kPlanTag)
    receivePlan(data + 1, size - 1);
  else
    receiveLedger(data + 1, size - 1);
  return 0;
}
