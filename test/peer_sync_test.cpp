// Two robots, two masters: robot2's /robot2/roam/map_out reaches a subscriber on
// robot1's master through roam_peer_sync; robot2's master stopping unregisters it
// within ~link_timeout; robot2 restarting (new master, new publisher process) brings
// delivery back. Prints the measured times (README, roam_peer_sync).
#include "child_process.h"
#include "ros_test_support.h"
#include "roam_peer_sync/xmlrpc_master_client.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdio>
#include <mutex>

using roam::peer_sync::MasterAddress;
using roam::peer_sync::MasterApiError;
using roam::peer_sync::TopicPublishers;
using roam::peer_sync::XmlRpcMasterClient;
using roam::test::ChildProcess;
using roam::test::waitFor;

namespace {

constexpr double kLinkTimeout = 2.0;
constexpr double kPollPeriod = 0.2;
constexpr double kCallTimeout = 0.5;
const std::string kTopic = "/robot2/roam/map_out";
const std::string kMirrorCaller = "/robot1/peer_sync/robot2/robot2/talker";

// A port in 13000-13999 (the range this project's hand-started masters use) that
// nothing listens on now.
int freePort() {
  for (int i = 0; i < 1000; ++i) {
    const int port = 13000 + (getpid() * 7 + i * 37) % 1000;
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    a.sin_port = htons(port);
    const bool free = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
    close(fd);
    if (free) return port;
  }
  throw std::runtime_error("no free port in 13000-13999");
}

double since(const ros::WallTime& t) { return (ros::WallTime::now() - t).toSec(); }

class PeerSyncTest : public ::testing::Test {
 protected:
  PeerSyncTest()
      : port_(freePort()),
        robot2_uri_("http://localhost:" + std::to_string(port_)),
        master1_({ros::master::getHost(), static_cast<int>(ros::master::getPort())}, "/peer_sync_test", 1.0),
        master2_({"localhost", port_}, "/peer_sync_test", 1.0),
        rosout_(nh_),
        sub_(nh_.subscribe<std_msgs::String>(kTopic, 100, [this](const std_msgs::String::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          received_.push_back(m->data);
        })),
        status_sub_(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
            "/robot1/peer_sync/status", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
              std::lock_guard<std::mutex> lock(mutex_);
              status_ = *m;
            })) {
    spinner_.start();
  }

  std::unique_ptr<ChildProcess> startPeerSync() {
    XmlRpc::XmlRpcValue team;
    team.setSize(2);
    team[0]["id"] = "robot1";
    team[0]["master_uri"] = ros::master::getURI();
    team[1]["id"] = "robot2";
    team[1]["master_uri"] = robot2_uri_;
    ros::param::set("/robot1/peer_sync/team", team);
    return std::make_unique<ChildProcess>(std::vector<std::string>{
        ROAM_PEER_SYNC_EXECUTABLE, "__name:=peer_sync", "__ns:=/robot1", "_link_timeout:=" + std::to_string(kLinkTimeout),
        "_poll_period:=" + std::to_string(kPollPeriod), "_call_timeout:=" + std::to_string(kCallTimeout),
        "_status_period:=0.2"});
  }
  std::unique_ptr<ChildProcess> startRobot2Master() {
    // rosmaster itself rather than roscore: roslaunch starts the master in a session
    // of its own, out of reach of a signal to the process the test started.
    auto master = std::make_unique<ChildProcess>(std::vector<std::string>{"rosmaster", "--core", "-p", std::to_string(port_)},
                                                 std::vector<std::string>{"ROS_MASTER_URI=" + robot2_uri_});
    EXPECT_TRUE(waitFor([&] { return answers(master2_); }, 20.0)) << "robot2's master did not start";
    return master;
  }
  std::unique_ptr<ChildProcess> startRobot2Talker() {
    auto talker = std::make_unique<ChildProcess>(
        std::vector<std::string>{ROAM_PEER_SYNC_TALKER, "__ns:=/robot2", "__name:=talker"},
        std::vector<std::string>{"ROS_MASTER_URI=" + robot2_uri_});
    EXPECT_TRUE(waitFor([&] { return publishersOf(master2_, kTopic) == std::vector<std::string>{"/robot2/talker"}; },
                        20.0));
    return talker;
  }

  static bool answers(XmlRpcMasterClient& m) {
    try {
      m.publishers();
      return true;
    } catch (const MasterApiError&) {
      return false;
    }
  }
  static std::vector<std::string> publishersOf(XmlRpcMasterClient& m, const std::string& topic) {
    try {
      const TopicPublishers p = m.publishers();
      const auto it = p.find(topic);
      return it == p.end() ? std::vector<std::string>() : it->second;
    } catch (const MasterApiError&) {
      return {};
    }
  }
  /// Every publisher registration robot1's master holds under robot2's mirror prefix.
  std::vector<std::string> mirroredOnRobot1() {
    std::vector<std::string> mirrored;
    for (const auto& [topic, nodes] : master1_.publishers())
      for (const std::string& n : nodes)
        if (n.rfind("/robot1/peer_sync/robot2/", 0) == 0) mirrored.push_back(topic + " " + n);
    return mirrored;
  }
  size_t receivedFrom(pid_t pid) {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::count(received_.begin(), received_.end(), std::to_string(pid));
  }
  size_t receivedCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.size();
  }
  /// robot2's status value `key`, "" until a status names robot2.
  std::string status(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : status_.status)
      if (s.name == "peer_sync: robot2")
        for (const auto& kv : s.values)
          if (kv.key == key) return kv.value;
    return "";
  }
  bool logged(const std::string& text) {
    return !rosout_.find([&](const rosgraph_msgs::Log& m) { return m.msg.find(text) != std::string::npos; }).empty();
  }

  ros::NodeHandle nh_;
  const int port_;
  const std::string robot2_uri_;
  XmlRpcMasterClient master1_, master2_;
  roam::test::RosoutRecord rosout_;
  std::mutex mutex_;
  std::vector<std::string> received_;
  diagnostic_msgs::DiagnosticArray status_;
  ros::Subscriber sub_, status_sub_;
  ros::AsyncSpinner spinner_{2};
};

}  // namespace

TEST_F(PeerSyncTest, DeliversAcrossMastersUnregistersOnLinkLossAndRecovers) {
  // robot1 first: robot2's master does not exist yet.
  auto peer_sync = startPeerSync();
  ASSERT_TRUE(waitFor([&] { return status("link") == "down" && status("last_contact_age") == "never"; }, 20.0));
  // The first warning may go out before this test's /rosout subscription is connected;
  // the next comes one throttle period (10 s) later.
  ASSERT_TRUE(waitFor([&] { return logged("peer robot2 (" + robot2_uri_ + ") unreachable"); }, 15.0));

  auto master2 = startRobot2Master();
  auto talker = startRobot2Talker();
  const ros::WallTime appeared = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return receivedFrom(talker->pid()) > 0; }, 10.0)) << "nothing arrived through peer sync";
  const double first_delivery = since(appeared);
  // Only the matching topic, registered under the mirror's caller id with the talker's
  // own URI (TCPROS straight to robot2's node); robot2's /rosout, /rosout_agg, the
  // unmatched map_debug and robot1's own plan_out stay on robot2's master.
  EXPECT_EQ(mirroredOnRobot1(), std::vector<std::string>{kTopic + " " + kMirrorCaller});
  EXPECT_EQ(master1_.lookupNode(kMirrorCaller), master2_.lookupNode("/robot2/talker"));
  EXPECT_TRUE(waitFor([&] { return status("link") == "up" && status("topics") == "1"; }, 5.0));
  EXPECT_TRUE(waitFor([&] { return logged("peer robot2 (" + robot2_uri_ + "): link up"); }, 5.0));

  // robot2's master goes away (its publisher lives on): robot1's master must drop the
  // registration after link_timeout, and its subscriber the connection.
  master2->stop(SIGKILL);
  const ros::WallTime died = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return publishersOf(master1_, kTopic).empty(); }, kLinkTimeout + 5.0));
  const double unregistered = since(died);
  EXPECT_GE(unregistered, kLinkTimeout - kPollPeriod - kCallTimeout);
  EXPECT_LE(unregistered, kLinkTimeout + kPollPeriod + 2 * kCallTimeout + 0.5);
  EXPECT_TRUE(waitFor([&] { return logged("peer robot2 (" + robot2_uri_ + "): link down"); }, 5.0));
  EXPECT_TRUE(waitFor([&] { return status("link") == "down"; }, 5.0));
  ros::WallDuration(0.3).sleep();
  const size_t before = receivedCount();
  ros::WallDuration(1.0).sleep();
  EXPECT_EQ(receivedCount(), before) << "the subscriber still hears robot2 after the unregistration";
  talker->stop(SIGKILL);  // its master is gone: no clean unregistration to wait for

  // robot2 restarts: a new master on the same port, a new publisher process (new URI).
  master2 = startRobot2Master();
  talker = startRobot2Talker();
  const ros::WallTime restarted = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return receivedFrom(talker->pid()) > 0; }, 10.0)) << "delivery did not come back";
  const double restored = since(restarted);
  EXPECT_EQ(master1_.lookupNode(kMirrorCaller), master2_.lookupNode("/robot2/talker"));

  // Stopping peer sync leaves nothing on robot1's master.
  peer_sync->stop();
  EXPECT_TRUE(mirroredOnRobot1().empty());

  std::printf("first_delivery_s: %.2f\nunregister_after_master_death_s: %.2f\nrestored_delivery_s: %.2f\n",
              first_delivery, unregistered, restored);
  RecordProperty("first_delivery_s", std::to_string(first_delivery));
  RecordProperty("unregister_after_master_death_s", std::to_string(unregistered));
  RecordProperty("restored_delivery_s", std::to_string(restored));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "peer_sync_test");
  return RUN_ALL_TESTS();
}
