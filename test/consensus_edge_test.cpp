// roam/Consensus at its network edge (test/consensus_edge.test): messages from robots
// outside the team, with this robot's own id, on another robot's topic, over the size
// limit, or with an undecodable payload or plan are dropped with a warning and counted
// in consensus_stats, while the node keeps running and still integrates a good map.
// A node with ~wait_for_alignment sends nothing and drops everything until its
// `aligned` says true.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <roam/LedgerMessage.h>
#include <roam/SemanticOctomap.h>
#include <roam/TeamPlanMessage.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <map>
#include <mutex>
#include <string>

#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace {

/// The consensus node of robot `self` (test/consensus_edge.test) and the topics of its
/// neighbour `peer`.
class ConsensusNode : public ::testing::Test {
 protected:
  ConsensusNode(const std::string& self, const std::string& peer)
      : log_(nh_),
        map_options_(roam::mapOptionsFromRos(ros::NodeHandle("/" + self + "/semantic_mapping"))),
        own_pub_(nh_.advertise<roam::SemanticOctomap>("/" + self + "/semantic_octomap", 1, true)),
        map_pub_(nh_.advertise<roam::SemanticOctomap>("/" + peer + "/roam/map_out", 10)),
        plan_pub_(nh_.advertise<roam::TeamPlanMessage>("/" + peer + "/roam/plan_out", 10)),
        stats_sub_(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
            "/" + self + "/consensus_stats", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
              std::lock_guard<std::mutex> lock(mutex_);
              ++stats_count_;
              stats_.clear();
              for (const auto& kv : m->status.at(0).values) stats_[kv.key] = kv.value;
            })),
        ledger_sub_(nh_.subscribe<roam::LedgerMessage>("/" + self + "/roam/ledger_out", 10,
                                                      [this](const roam::LedgerMessage::ConstPtr&) { ++ledgers_; })),
        maps_out_sub_(nh_.subscribe<roam::SemanticOctomap>(
            "/" + self + "/roam/map_out", 10, [this](const roam::SemanticOctomap::ConstPtr&) { ++maps_out_; })),
        spinner_(2) {
    spinner_.start();
  }

  /// A full map message of `robot` holding voxels observed occupied with `label` in a box.
  roam::SemanticOctomap mapMessage(const std::string& robot, double x0, uint16_t label) {
    roam::SemanticOcTree tree(map_options_);
    std::vector<roam::VoxelObservation> batch;
    for (double x = x0; x < x0 + 1.0; x += 0.2)
      for (double y = 0.1; y < 1.0; y += 0.2) batch.push_back({roam::mortonCode(tree.coordToKey(x, y, 0.1)), label, false, {}});
    tree.integrateObservations(batch);
    roam::SemanticOctomap msg;
    msg.header.frame_id = "world";
    msg.robot_id = robot;
    msg.map_version = 1;
    msg.resolution = map_options_.resolution;
    msg.num_stored_classes = static_cast<uint8_t>(map_options_.num_stored_classes);
    msg.codec = roam::MapCodec::kName;
    msg.data = roam::MapCodec::encode(tree, roam::MapEncodeOptions());
    msg.uncompressed_size = roam::MapCodec::declaredBodySize(msg.data);
    return msg;
  }

  std::string stat(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = stats_.find(key);
    return it == stats_.end() ? "" : it->second;
  }
  int statsCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_count_;
  }
  /// Waits until consensus_stats counts `n` drops of `kind`.
  bool dropped(const std::string& kind, int n) {
    return roam::test::waitFor([&] { return stat("dropped " + kind) == std::to_string(n); }, 10.0);
  }
  /// A WARN of the consensus node containing `text`.
  bool warned(const std::string& text) {
    return roam::test::waitFor(
        [&] {
          return !log_.find([&](const rosgraph_msgs::Log& m) {
                   return m.level == rosgraph_msgs::Log::WARN && m.msg.find(text) != std::string::npos;
                 }).empty();
        },
        10.0);
  }

  ros::NodeHandle nh_;
  roam::test::RosoutRecord log_;
  roam::SemanticOcTreeOptions map_options_;
  ros::Publisher own_pub_, map_pub_, plan_pub_;
  std::mutex mutex_;
  std::map<std::string, std::string> stats_;
  int stats_count_ = 0;
  std::atomic<int> ledgers_{0}, maps_out_{0};
  ros::Subscriber stats_sub_, ledger_sub_, maps_out_sub_;
  ros::AsyncSpinner spinner_;
};

class ConsensusEdge : public ConsensusNode {
 protected:
  ConsensusEdge() : ConsensusNode("robot1", "robot2") {}
};

class ConsensusAlignment : public ConsensusNode {
 protected:
  ConsensusAlignment()
      : ConsensusNode("robot4", "robot5"), aligned_pub_(nh_.advertise<std_msgs::Bool>("/robot4/aligned", 1, true)) {}

  ros::Publisher aligned_pub_;
};

TEST_F(ConsensusEdge, DropsBadMessagesWithAWarningAndKeepsRunning) {
  ASSERT_TRUE(roam::test::waitFor([&] { return statsCount() > 0 && ledgers_ > 0; }, 30.0)) << "the node is not up";
  ASSERT_TRUE(roam::test::waitFor([&] { return map_pub_.getNumSubscribers() > 0 && plan_pub_.getNumSubscribers() > 0; }, 10.0));
  own_pub_.publish(mapMessage("robot1", 0.1, 2));

  map_pub_.publish(mapMessage("intruder", 2.1, 3));
  EXPECT_TRUE(dropped("unknown robot", 1));
  EXPECT_TRUE(warned("'intruder' is not in the team"));

  map_pub_.publish(mapMessage("robot1", 2.1, 3));
  EXPECT_TRUE(dropped("own id", 1));
  map_pub_.publish(mapMessage("robot3", 2.1, 3));
  EXPECT_TRUE(dropped("wrong topic", 1));
  EXPECT_TRUE(warned("'robot3' on the topic of 'robot2'"));

  roam::SemanticOctomap oversized = mapMessage("robot2", 2.1, 3);
  oversized.data.resize(300000, 0);
  map_pub_.publish(oversized);
  EXPECT_TRUE(dropped("oversized", 1));
  EXPECT_TRUE(warned("limit 200000"));

  roam::SemanticOctomap corrupt = mapMessage("robot2", 2.1, 3);
  for (size_t i = 8; i < corrupt.data.size(); ++i) corrupt.data[i] = static_cast<uint8_t>(i * 31);
  map_pub_.publish(corrupt);
  EXPECT_TRUE(dropped("bad map", 1));
  EXPECT_TRUE(warned("map message from 'robot2' dropped"));

  roam::TeamPlanMessage plan;
  plan.header.frame_id = "world";
  plan.robot_id = "robot2";
  plan.round = 1;
  plan.robots = 3;
  plan.horizon = 5;
  plan.poses.resize(14);  // 3 x 5 declared
  plan_pub_.publish(plan);
  EXPECT_TRUE(dropped("bad plan", 1));
  EXPECT_TRUE(warned("holds 14"));
  EXPECT_EQ(stat("messages_dropped"), "6");

  // Still running: a good map of robot2 is integrated (phi between the two maps > 0)
  // and the ledger heartbeat goes on.
  const int ledgers = ledgers_;
  map_pub_.publish(mapMessage("robot2", 2.1, 3));
  EXPECT_TRUE(roam::test::waitFor([&] { return !stat("phi_robot2").empty(); }, 10.0));
  EXPECT_GT(std::stod(stat("phi_robot2").empty() ? "0" : stat("phi_robot2")), 0.0);
  EXPECT_TRUE(roam::test::waitFor([&] { return ledgers_ > ledgers; }, 5.0));
  EXPECT_EQ(stat("messages_dropped"), "6");
}

TEST_F(ConsensusAlignment, SendsAndAcceptsNothingUntilAligned) {
  ASSERT_TRUE(roam::test::waitFor([&] { return statsCount() > 0; }, 30.0)) << "the node is not up";
  ASSERT_TRUE(roam::test::waitFor([&] { return map_pub_.getNumSubscribers() > 0; }, 10.0));
  EXPECT_EQ(stat("aligned"), "false");
  own_pub_.publish(mapMessage("robot4", 0.1, 2));

  map_pub_.publish(mapMessage("robot5", 2.1, 3));
  EXPECT_TRUE(dropped("not aligned", 1));
  EXPECT_TRUE(warned("map message on the topic of 'robot5' dropped: not aligned"));
  // Several map and ledger periods (0.5 s, 1 s) with the own map at hand: silence.
  ros::WallDuration(3.0).sleep();
  EXPECT_EQ(maps_out_, 0);
  EXPECT_EQ(ledgers_, 0);
  EXPECT_TRUE(stat("phi_robot5").empty());

  std_msgs::Bool aligned;
  aligned.data = true;
  aligned_pub_.publish(aligned);
  EXPECT_TRUE(roam::test::waitFor([&] { return stat("aligned") == "true"; }, 10.0));
  EXPECT_TRUE(roam::test::waitFor([&] { return maps_out_ > 0 && ledgers_ > 0; }, 10.0));
  map_pub_.publish(mapMessage("robot5", 2.1, 3));
  EXPECT_TRUE(roam::test::waitFor([&] { return !stat("phi_robot5").empty(); }, 10.0));
  EXPECT_GT(std::stod(stat("phi_robot5").empty() ? "0" : stat("phi_robot5")), 0.0);
  EXPECT_EQ(stat("messages_dropped"), "1");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_consensus_edge_test");
  return RUN_ALL_TESTS();
}
