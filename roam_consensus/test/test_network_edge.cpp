// The robot's network edge without ROS: which peer messages the gate admits, what it
// counts, the bandwidth meter, and the planning modes of Sec. 6.6.2.
#include <gtest/gtest.h>

#include <stdexcept>

#include "roam_consensus/bandwidth_meter.h"
#include "roam_consensus/message_gate.h"
#include "roam_consensus/planning_mode.h"

namespace roam {
namespace {

TEST(MessageGate, AdmitsTeamPeersOnTheirOwnTopics) {
  MessageGate gate({"robot1", "robot2", "robot3"}, 0);
  EXPECT_EQ(gate.admit("robot2", "robot2", 100, 100), 1);
  EXPECT_EQ(gate.admit("robot3", "robot3", 0, 100), 2);
  EXPECT_EQ(gate.dropped(), 0u);
  EXPECT_EQ(gate.indexOf("robot3"), 2);
  EXPECT_EQ(gate.indexOf("robot9"), -1);
}

TEST(MessageGate, DropsStrangersItselfImpostorsAndOversizedMessages) {
  MessageGate gate({"robot1", "robot2", "robot3"}, 0);
  EXPECT_FALSE(gate.admit("robot2", "intruder", 10, 100));
  EXPECT_NE(gate.lastReason().find("'intruder' is not in the team"), std::string::npos) << gate.lastReason();
  EXPECT_FALSE(gate.admit("robot2", "robot1", 10, 100));
  EXPECT_NE(gate.lastReason().find("own"), std::string::npos) << gate.lastReason();
  EXPECT_FALSE(gate.admit("robot2", "robot3", 10, 100));
  EXPECT_NE(gate.lastReason().find("topic of 'robot2'"), std::string::npos) << gate.lastReason();
  EXPECT_FALSE(gate.admit("robot2", "robot2", 101, 100));
  EXPECT_NE(gate.lastReason().find("101 bytes"), std::string::npos) << gate.lastReason();
  EXPECT_EQ(gate.lastKind(), "oversized");
  gate.reject("corrupt map");
  EXPECT_EQ(gate.dropped(), 5u);
  const std::map<std::string, uint64_t> expected{{"unknown robot", 1}, {"own id", 1}, {"wrong topic", 1},
                                                 {"oversized", 1}, {"corrupt map", 1}};
  EXPECT_EQ(gate.droppedByKind(), expected);
  // Rejections do not close the gate.
  EXPECT_EQ(gate.admit("robot2", "robot2", 100, 100), 1);
}

TEST(MessageGate, RefusesBadTeams) {
  EXPECT_THROW(MessageGate({}, 0), std::invalid_argument);
  EXPECT_THROW(MessageGate({"robot1", "robot1"}, 0), std::invalid_argument);
  EXPECT_THROW(MessageGate({"robot1", ""}, 0), std::invalid_argument);
  EXPECT_THROW(MessageGate({"robot1", "robot2"}, 2), std::invalid_argument);
}

TEST(BandwidthMeter, MeanRatesSinceTheStart) {
  BandwidthMeter meter(10.0);
  EXPECT_EQ(meter.sentPerSecond(10.0), 0.0);
  meter.sent(300, "map");
  meter.sent(100, "plan");
  meter.sent(20, "map");
  meter.received(50, "ledger");
  EXPECT_EQ(meter.sentBytes(), 420u);
  EXPECT_DOUBLE_EQ(meter.sentPerSecond(14.0), 105.0);
  EXPECT_DOUBLE_EQ(meter.receivedPerSecond(15.0), 10.0);
  // Per kind: what the budget goes to.
  EXPECT_DOUBLE_EQ(meter.sentPerSecond("map", 14.0), 80.0);
  EXPECT_DOUBLE_EQ(meter.sentPerSecond("plan", 14.0), 25.0);
  EXPECT_EQ(meter.sentPerSecond("pose", 14.0), 0.0);
  EXPECT_DOUBLE_EQ(meter.receivedPerSecond("ledger", 15.0), 10.0);
  ASSERT_EQ(meter.sentByKind().size(), 2u);
  EXPECT_EQ(meter.sentByKind().at("map"), 320u);
  EXPECT_EQ(meter.receivedByKind().size(), 1u);
}

TEST(PlanningMode, SwitchesOffWhatSec662Says) {
  const TeamPlanOptions table61;
  const TeamPlanOptions collaborative = withPlanningMode(table61, planningModeFromString("collaborative"));
  EXPECT_EQ(collaborative.consensus_step, table61.consensus_step);
  EXPECT_EQ(collaborative.overlap_weight, table61.overlap_weight);
  EXPECT_EQ(collaborative.iterations, table61.iterations);
  const TeamPlanOptions egocentric = withPlanningMode(table61, planningModeFromString("egocentric"));
  EXPECT_EQ(egocentric.consensus_step, 0.0);
  EXPECT_EQ(egocentric.overlap_weight, 0.0);
  EXPECT_EQ(egocentric.iterations, table61.iterations);
  EXPECT_EQ(egocentric.gradient_step, table61.gradient_step);
  const TeamPlanOptions frontier = withPlanningMode(table61, planningModeFromString("frontier"));
  EXPECT_EQ(frontier.iterations, 0);
  EXPECT_EQ(frontier.consensus_step, table61.consensus_step);
  EXPECT_THROW(planningModeFromString("selfish"), std::invalid_argument);
}

}  // namespace
}  // namespace roam
