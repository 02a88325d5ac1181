// roam/Consensus at its network edge (test/consensus_edge.test): messages from robots
// outside the team, with this robot's own id, on another robot's topic, over the size
// limit, or with an undecodable payload or plan are dropped with a warning and counted
// in consensus_stats, while the node keeps running and still integrates a good map.
// Maps it cannot trust (another resolution or K_s, fields that contradict the payload,
// a payload that would inflate past ~max_map_decoded_bytes) and a 1 kHz flood of bad
// plans change nothing, are counted on /diagnostics too, and are logged throttled.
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
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "ros_test_support.h"
#include "roam_consensus/map_rounds.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/ros/map_message.h"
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
        ledger_pub_(nh_.advertise<roam::LedgerMessage>("/" + peer + "/roam/ledger_out", 10)),
        stats_sub_(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
            "/" + self + "/consensus_stats", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
              std::lock_guard<std::mutex> lock(mutex_);
              ++stats_count_;
              stats_.clear();
              for (const auto& kv : m->status.at(0).values) stats_[kv.key] = kv.value;
            })),
        ledger_sub_(nh_.subscribe<roam::LedgerMessage>("/" + self + "/roam/ledger_out", 10,
                                                      [this](const roam::LedgerMessage::ConstPtr& m) {
                                                        std::lock_guard<std::mutex> lock(mutex_);
                                                        full_map_from_ = m->full_map_from;
                                                        ++ledgers_;
                                                      })),
        maps_out_sub_(nh_.subscribe<roam::SemanticOctomap>("/" + self + "/roam/map_out", 10,
                                                           [this](const roam::SemanticOctomap::ConstPtr& m) {
                                                             full_maps_out_ += !m->is_delta;
                                                             ++maps_out_;
                                                           })),
        spinner_(2) {
    spinner_.start();
  }

  /// A full map message of `robot` holding voxels observed occupied with `label` in a
  /// box of `edge` x `edge` m on the floor, `layers` voxels high; with `checkered` every
  /// other voxel holds `other` instead, so that no eight siblings are pruned into one.
  roam::SemanticOctomap mapMessage(const std::string& robot, double x0, uint16_t label, double edge = 1.0,
                                   int layers = 1, uint16_t other = 0, bool checkered = false) {
    roam::SemanticOctomap msg = roam::mapMessage(
        roam::MapCodec::encode(*boxMap(x0, label, edge, layers, other, checkered), roam::MapEncodeOptions()),
        map_options_, robot, 1);
    msg.header.frame_id = "world";
    msg.header.stamp = ros::Time(rounds_.start(rounds_.roundAt(ros::WallTime::now().toSec())));
    return msg;
  }

  /// The tree of mapMessage().
  std::unique_ptr<roam::SemanticOcTree> boxMap(double x0, uint16_t label, double edge = 1.0, int layers = 1,
                                               uint16_t other = 0, bool checkered = false) {
    auto tree = std::make_unique<roam::SemanticOcTree>(map_options_);
    std::vector<roam::VoxelObservation> batch;
    const double r = map_options_.resolution;
    int i = 0;
    for (double x = x0; x < x0 + edge; x += r, ++i)
      for (double y = r / 2; y < edge; y += r, ++i)
        for (int z = 0; z < layers; ++z)
          batch.push_back({roam::mortonCode(tree->coordToKey(x, y, (z + 0.5) * r)),
                           checkered && (i + z) % 2 ? other : label, false, {}});
    tree->integrateObservations(batch);
    return tree;
  }

  /// Sends a neighbour's map as the neighbour would: early in a round of the node,
  /// stamped with the round's start, so that the node integrates it in that round.
  void publishInRound(roam::SemanticOctomap msg) {
    double now = ros::WallTime::now().toSec();
    while (now - rounds_.start(rounds_.roundAt(now)) > 0.2 * rounds_.period()) {
      ros::WallDuration(0.01).sleep();
      now = ros::WallTime::now().toSec();
    }
    msg.header.stamp = ros::Time(rounds_.start(rounds_.roundAt(now)));
    map_pub_.publish(msg);
  }

  /// A plan of robot2 that declares 3 robots x 5 poses but holds 14.
  static roam::TeamPlanMessage planOf14Poses() {
    roam::TeamPlanMessage plan;
    plan.header.frame_id = "world";
    plan.robot_id = "robot2";
    plan.round = 1;
    plan.robots = 3;
    plan.horizon = 5;
    plan.poses.resize(14 * 7);  // x, y, z, qx, qy, qz, qw a pose
    return plan;
  }

  /// The node's newest ledger's full_map_from.
  std::vector<std::string> fullMapFrom() {
    std::lock_guard<std::mutex> lock(mutex_);
    return full_map_from_;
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

  /// The nodes' rounds (~map_publish_period 0.5 s in test/consensus_edge.test).
  const roam::MapRounds rounds_{0.5, 0.25};
  ros::NodeHandle nh_;
  roam::test::RosoutRecord log_;
  roam::SemanticOcTreeOptions map_options_;
  ros::Publisher own_pub_, map_pub_, plan_pub_, ledger_pub_;
  std::mutex mutex_;
  std::map<std::string, std::string> stats_;
  std::vector<std::string> full_map_from_;
  int stats_count_ = 0;
  std::atomic<int> ledgers_{0}, maps_out_{0}, full_maps_out_{0};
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

  const roam::TeamPlanMessage plan = planOf14Poses();
  plan_pub_.publish(plan);
  EXPECT_TRUE(dropped("bad plan", 1));
  EXPECT_TRUE(warned("holds 14"));
  EXPECT_EQ(stat("messages_dropped"), "6");

  // Still running: a good map of robot2 is integrated (phi between the two maps > 0)
  // and the ledger heartbeat goes on.
  const int ledgers = ledgers_;
  publishInRound(mapMessage("robot2", 2.1, 3));
  EXPECT_TRUE(roam::test::waitFor([&] { return !stat("phi_robot2").empty(); }, 10.0));
  EXPECT_GT(std::stod(stat("phi_robot2").empty() ? "0" : stat("phi_robot2")), 0.0);
  EXPECT_TRUE(roam::test::waitFor([&] { return ledgers_ > ledgers; }, 5.0));
  EXPECT_EQ(stat("messages_dropped"), "6");
}

// Runs after DropsBadMessagesWithAWarningAndKeepsRunning (the same node): robot2's good
// map is integrated, so every drop below must leave its phi and the time of its last
// integration as they were.
TEST_F(ConsensusEdge, DropsMapsItCannotTrustAndFloodsWithoutChangingTheTeamMap) {
  roam::test::DiagnosticsRecord diagnostics(nh_);
  const std::string node = "roam/Consensus: robot1";
  ASSERT_TRUE(roam::test::waitFor([&] { return !stat("phi_robot2 stamp").empty(); }, 30.0));
  ASSERT_TRUE(roam::test::waitFor([&] { return map_pub_.getNumSubscribers() > 0; }, 10.0));
  const std::string phi = stat("phi_robot2"), phi_stamp = stat("phi_robot2 stamp");
  const uint64_t dropped_before = std::stoull(stat("messages_dropped"));
  ASSERT_TRUE(roam::test::waitFor([&] { return diagnostics.has(node); }, 10.0)) << "nothing on /diagnostics";
  const uint64_t counted_before = diagnostics.countWith(node, {"dropped map from robot2"});

  std::vector<std::pair<roam::SemanticOctomap, std::string>> bad;
  roam::SemanticOctomap finer = mapMessage("robot2", 2.1, 3);
  finer.resolution = map_options_.resolution / 2;
  bad.push_back({finer, "a map of resolution"});
  roam::SemanticOctomap other_ks = mapMessage("robot2", 2.1, 3);
  other_ks.num_stored_classes = static_cast<uint8_t>(map_options_.num_stored_classes + 1);
  bad.push_back({other_ks, "a map with K_s"});
  roam::SemanticOctomap lying_size = mapMessage("robot2", 2.1, 3);
  lying_size.uncompressed_size += 1;
  bad.push_back({lying_size, "differs from the payload's declared"});
  roam::SemanticOctomap lying_delta = mapMessage("robot2", 2.1, 3);
  lying_delta.is_delta = true;
  bad.push_back({lying_delta, "is_delta true differs from the payload"});
  roam::SemanticOctomap truncated = mapMessage("robot2", 2.1, 3);
  truncated.data.resize(truncated.data.size() - 7);
  bad.push_back({truncated, "map message from 'robot2' dropped"});
  // 12 x 12 m x 8 voxels of two classes in a checkerboard: about 29 k leaves that zstd
  // packs below the 200 kB wire limit but that inflate past the test's 100 kB
  // ~max_map_decoded_bytes.
  roam::SemanticOctomap bomb = mapMessage("robot2", 2.1, 3, 12.0, 8, map_options_.palette.classes().front().id, true);
  ASSERT_LT(bomb.data.size(), 200000u);
  ASSERT_GT(bomb.uncompressed_size, 100000u);
  bad.push_back({bomb, "exceeds the limit of 100000"});
  roam::SemanticOctomap between_rounds = mapMessage("robot2", 2.1, 3);
  between_rounds.header.stamp += ros::Duration(0.2);
  bad.push_back({between_rounds, "starts no round of t_m^pub = 0.5 s"});

  for (const auto& [msg, warning] : bad) {
    map_pub_.publish(msg);
    EXPECT_TRUE(warned(warning)) << warning;
  }
  EXPECT_TRUE(roam::test::waitFor(
      [&] { return std::stoull(stat("messages_dropped")) == dropped_before + bad.size(); }, 10.0));
  EXPECT_TRUE(roam::test::waitFor(
      [&] { return diagnostics.countWith(node, {"dropped map from robot2"}) == counted_before + bad.size(); }, 10.0));

  // 1000 bad plans at 1 kHz: the subscriber's queue sheds most of them; those that get
  // through are dropped, counted and logged once, and the node keeps its heartbeat.
  const roam::TeamPlanMessage plan = planOf14Poses();
  const auto holds14 = [](const rosgraph_msgs::Log& m) { return m.msg.find("holds 14") != std::string::npos; };
  const size_t warnings_before = log_.count(holds14);
  ros::Rate kHz(1000.0);
  for (int i = 0; i < 1000; ++i) {
    plan_pub_.publish(plan);
    kHz.sleep();
  }
  const int ledgers = ledgers_;
  EXPECT_TRUE(roam::test::waitFor([&] { return ledgers_ > ledgers; }, 5.0)) << "the node stopped";
  EXPECT_TRUE(roam::test::waitFor([&] { return diagnostics.countWith(node, {"dropped plan from robot2"}) > 5; }, 10.0));
  const size_t warnings = log_.count(holds14) - warnings_before;
  EXPECT_LE(warnings, 2u) << "the flood is not throttled";

  EXPECT_EQ(stat("phi_robot2"), phi);
  EXPECT_EQ(stat("phi_robot2 stamp"), phi_stamp);
}

TEST_F(ConsensusEdge, AsksForAFullMapAfterAMissedDeltaAndSendsOneWhenAsked) {
  ASSERT_TRUE(roam::test::waitFor([&] { return statsCount() > 0 && ledgers_ > 0; }, 30.0)) << "the node is not up";
  ASSERT_TRUE(roam::test::waitFor([&] { return map_pub_.getNumSubscribers() > 0; }, 10.0));
  // robot2's full map (version 10), then its version 12: version 11 was lost.
  roam::SemanticOctomap full = mapMessage("robot2", 2.1, 3);
  full.map_version = 10;
  publishInRound(full);
  const std::unique_ptr<roam::SemanticOcTree> held = boxMap(2.1, 3), newer = boxMap(2.1, 4);
  roam::SemanticOctomap gap = roam::mapMessage(
      roam::MapCodec::encodeDelta(*newer, *held, roam::MapDeltaOptions{0.01f}, roam::MapEncodeOptions()),
      map_options_, "robot2", 12);
  ASSERT_TRUE(gap.is_delta);
  gap.header.frame_id = "world";
  publishInRound(gap);
  EXPECT_TRUE(warned("without its base version"));
  EXPECT_TRUE(roam::test::waitFor([&] { return fullMapFrom() == std::vector<std::string>{"robot2"}; }, 5.0))
      << "the node's ledger does not ask robot2 for a full map";
  full.map_version = 13;
  publishInRound(full);
  EXPECT_TRUE(roam::test::waitFor([&] { return fullMapFrom().empty(); }, 5.0)) << "still asking after a full map";

  // robot2 asks the node: its next map is full, and only that one (deltas after it).
  const int settled = maps_out_;
  ASSERT_TRUE(roam::test::waitFor([&] { return maps_out_ >= settled + 2; }, 5.0));  // the subscription's full map is past
  const int fulls = full_maps_out_, requests = std::stoi(stat("full_map_requests"));
  roam::LedgerMessage ask;
  ask.header.stamp = ros::Time::now();
  ask.robot_id = "robot2";
  ask.entries.resize(3);
  ask.full_map_from = {"robot3", "robot1"};
  ledger_pub_.publish(ask);
  EXPECT_TRUE(roam::test::waitFor([&] { return full_maps_out_ == fulls + 1; }, 3.0)) << "no full map when asked";
  EXPECT_TRUE(roam::test::waitFor([&] { return stat("full_map_requests") == std::to_string(requests + 1); }, 3.0));
  const int after = maps_out_;
  ASSERT_TRUE(roam::test::waitFor([&] { return maps_out_ >= after + 3; }, 5.0));
  EXPECT_EQ(full_maps_out_, fulls + 1) << "one request, one full map";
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
  publishInRound(mapMessage("robot5", 2.1, 3));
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
