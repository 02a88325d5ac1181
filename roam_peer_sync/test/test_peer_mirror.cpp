#include "roam_peer_sync/peer_mirror.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>

using namespace roam::peer_sync;

namespace {

// An in-memory ROS master with the registration rules of rosmaster that matter here:
// a caller id is bound to one URI, and registering it with another URI while it holds
// registrations "bumps" the old URI (rosmaster tells that node to shut down).
struct InMemoryMaster {
  bool answering = true;
  bool fail_lookups = false;
  TopicPublishers publishers;
  TopicTypes types;
  std::map<std::string, std::string> node_uris;
  RegistrationSet registrations;
  std::vector<std::string> bumped_uris;
  bool fail_registrations = false;

  void publish(const std::string& topic, const std::string& type, const std::string& node, const std::string& uri) {
    publishers[topic].push_back(node);
    types[topic] = type;
    node_uris[node] = uri;
  }
};

class InMemoryClient : public MasterClient {
 public:
  explicit InMemoryClient(InMemoryMaster& m) : m_(m) {}
  TopicPublishers publishers() override {
    check();
    return m_.publishers;
  }
  TopicTypes topicTypes() override {
    check();
    return m_.types;
  }
  std::string lookupNode(const std::string& node) override {
    check();
    if (m_.fail_lookups || !m_.node_uris.count(node)) throw MasterApiError("lookupNode failed (code -1): unknown node");
    return m_.node_uris.at(node);
  }
  void registerPublisher(const Registration& r) override {
    check();
    if (m_.fail_registrations) throw MasterApiError("registerPublisher: no answer");
    for (auto it = m_.registrations.begin(); it != m_.registrations.end();) {
      if (it->caller_id == r.caller_id && it->caller_api != r.caller_api) {
        m_.bumped_uris.push_back(it->caller_api);
        it = m_.registrations.erase(it);
      } else {
        ++it;
      }
    }
    m_.registrations.insert(r);
  }
  void unregisterPublisher(const Registration& r) override {
    check();
    m_.registrations.erase(r);
  }

 private:
  void check() const {
    if (!m_.answering) throw MasterApiError("call at host:1: cannot connect");
  }
  InMemoryMaster& m_;
};

class PeerMirrorTest : public ::testing::Test {
 protected:
  PeerMirrorTest()
      : mirror_({"robot2", "http://host:2"}, "/robot1/peer_sync/robot2",
                TopicFilter(defaultTopicPatterns(), {"robot1", "robot2"}), 3.0,
                std::make_unique<InMemoryClient>(peer_), std::make_unique<InMemoryClient>(local_)) {
    peer_.publish("/robot2/roam/map_out", "roam/SemanticOctomap", "/robot2/consensus", "http://host:100/");
    peer_.publish("/robot2/roam/plan_out", "roam/TeamPlanMessage", "/robot2/consensus", "http://host:100/");
    peer_.publish("/robot2/roam/map_debug", "std_msgs/String", "/robot2/consensus", "http://host:100/");
    peer_.publish("/rosout", "rosgraph_msgs/Log", "/robot2/consensus", "http://host:100/");
    peer_.publish("/robot1/roam/map_out", "roam/SemanticOctomap", "/robot1/consensus", "http://host:900/");
  }

  Clock::time_point at(double s) const { return t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

  static Registration reg(const std::string& topic, const std::string& type, const std::string& node,
                          const std::string& uri) {
    return {topic, type, "/robot1/peer_sync/robot2" + node, uri};
  }
  RegistrationSet consensusAt(const std::string& uri) const {
    return {reg("/robot2/roam/map_out", "roam/SemanticOctomap", "/robot2/consensus", uri),
            reg("/robot2/roam/plan_out", "roam/TeamPlanMessage", "/robot2/consensus", uri)};
  }

  InMemoryMaster peer_, local_;
  PeerMirror mirror_;
  const Clock::time_point t0_ = Clock::now();
};

}  // namespace

TEST_F(PeerMirrorTest, RegistersTheFilteredPublishersWithThePeerNodesUri) {
  const PeerPoll p = mirror_.poll(at(0));
  EXPECT_EQ(p.change, PeerLink::Change::came_up);
  EXPECT_EQ(p.registered, 2u);
  EXPECT_TRUE(p.unreachable.empty());
  EXPECT_EQ(local_.registrations, consensusAt("http://host:100/"));
  const PeerStatus s = mirror_.status();
  EXPECT_TRUE(s.up);
  EXPECT_EQ(s.topics, 2u);
  EXPECT_EQ(s.registrations, 2u);
  ASSERT_TRUE(s.last_contact.has_value());
  EXPECT_EQ(*s.last_contact, at(0));
  // Nothing changed: nothing to do.
  const PeerPoll again = mirror_.poll(at(0.5));
  EXPECT_EQ(again.change, PeerLink::Change::none);
  EXPECT_EQ(again.registered + again.unregistered, 0u);
}

TEST_F(PeerMirrorTest, FollowsPublishersThatComeAndGo) {
  mirror_.poll(at(0));
  peer_.publish("/robot2/roam/map_out", "roam/SemanticOctomap", "/robot2/relay", "http://host:101/");
  PeerPoll p = mirror_.poll(at(0.5));
  EXPECT_EQ(p.registered, 1u);
  EXPECT_EQ(p.unregistered, 0u);
  EXPECT_EQ(mirror_.status().topics, 2u);
  EXPECT_EQ(mirror_.status().registrations, 3u);
  EXPECT_TRUE(local_.registrations.count(reg("/robot2/roam/map_out", "roam/SemanticOctomap", "/robot2/relay",
                                             "http://host:101/")));

  peer_.publishers.erase("/robot2/roam/plan_out");
  peer_.types["/robot2/roam/map_out"] = "std_msgs/String";  // a type change re-registers
  p = mirror_.poll(at(1.0));
  EXPECT_EQ(p.unregistered, 3u);
  EXPECT_EQ(p.registered, 2u);
  EXPECT_EQ(local_.registrations,
            (RegistrationSet{reg("/robot2/roam/map_out", "std_msgs/String", "/robot2/consensus", "http://host:100/"),
                             reg("/robot2/roam/map_out", "std_msgs/String", "/robot2/relay", "http://host:101/")}));
}

TEST_F(PeerMirrorTest, UnreachablePeerIsDownWithNothingRegistered) {
  peer_.answering = false;
  const PeerPoll p = mirror_.poll(at(0));
  EXPECT_EQ(p.change, PeerLink::Change::none);
  EXPECT_NE(p.unreachable.find("cannot connect"), std::string::npos);
  EXPECT_TRUE(local_.registrations.empty());
  const PeerStatus s = mirror_.status();
  EXPECT_FALSE(s.up);
  EXPECT_FALSE(s.last_contact.has_value());
  EXPECT_NE(s.last_error.find("cannot connect"), std::string::npos);
  // Masters may start in any order: the peer appearing later is picked up.
  peer_.answering = true;
  EXPECT_EQ(mirror_.poll(at(5)).change, PeerLink::Change::came_up);
  EXPECT_EQ(local_.registrations, consensusAt("http://host:100/"));
  EXPECT_TRUE(mirror_.status().last_error.empty());
}

TEST_F(PeerMirrorTest, SilenceShorterThanTheLinkTimeoutKeepsTheRegistrations) {
  mirror_.poll(at(0));
  peer_.answering = false;
  for (double t : {0.5, 1.5, 2.9}) {
    const PeerPoll p = mirror_.poll(at(t));
    EXPECT_EQ(p.change, PeerLink::Change::none) << t;
    EXPECT_EQ(p.unregistered, 0u) << t;
    EXPECT_TRUE(mirror_.status().up) << t;
  }
  EXPECT_EQ(local_.registrations.size(), 2u);
  peer_.answering = true;
  EXPECT_EQ(mirror_.poll(at(3.2)).change, PeerLink::Change::none);
  // The timeout counts from the last answer, 3.2 s, not from the first silence.
  peer_.answering = false;
  EXPECT_EQ(mirror_.poll(at(6.1)).change, PeerLink::Change::none);
  EXPECT_EQ(mirror_.poll(at(6.2)).change, PeerLink::Change::went_down);
}

TEST_F(PeerMirrorTest, LinkTimeoutUnregistersEverything) {
  mirror_.poll(at(0));
  peer_.answering = false;
  mirror_.poll(at(2.0));
  const PeerPoll p = mirror_.poll(at(3.0));
  EXPECT_EQ(p.change, PeerLink::Change::went_down);
  EXPECT_EQ(p.unregistered, 2u);
  EXPECT_TRUE(local_.registrations.empty());
  EXPECT_FALSE(mirror_.status().up);
  EXPECT_EQ(mirror_.status().registrations, 0u);
  EXPECT_EQ(mirror_.poll(at(4.0)).change, PeerLink::Change::none);
}

TEST_F(PeerMirrorTest, FailedLookupIsASilentPollNotARemoval) {
  mirror_.poll(at(0));
  peer_.fail_lookups = true;
  const PeerPoll p = mirror_.poll(at(1));
  EXPECT_FALSE(p.unreachable.empty());
  EXPECT_EQ(p.unregistered, 0u);
  EXPECT_EQ(local_.registrations.size(), 2u);
}

TEST_F(PeerMirrorTest, RestartedPeerIsReRegisteredWithTheNewUrisAndNobodyIsBumped) {
  mirror_.poll(at(0));
  peer_.answering = false;
  mirror_.poll(at(3.5));
  ASSERT_FALSE(mirror_.status().up);
  // The peer's master and nodes restart: same names, new ports.
  peer_.answering = true;
  peer_.node_uris["/robot2/consensus"] = "http://host:200/";
  const PeerPoll p = mirror_.poll(at(5));
  EXPECT_EQ(p.change, PeerLink::Change::came_up);
  EXPECT_EQ(local_.registrations, consensusAt("http://host:200/"));
  EXPECT_TRUE(local_.bumped_uris.empty());
}

TEST_F(PeerMirrorTest, NodeRestartWhileUpRemovesTheOldUriFirst) {
  mirror_.poll(at(0));
  peer_.node_uris["/robot2/consensus"] = "http://host:300/";
  const PeerPoll p = mirror_.poll(at(0.5));
  EXPECT_EQ(p.unregistered, 2u);
  EXPECT_EQ(p.registered, 2u);
  EXPECT_EQ(local_.registrations, consensusAt("http://host:300/"));
  EXPECT_TRUE(local_.bumped_uris.empty());
}

TEST_F(PeerMirrorTest, FailedLocalCallsAreRetried) {
  local_.fail_registrations = true;
  PeerPoll p = mirror_.poll(at(0));
  EXPECT_EQ(p.registered, 0u);
  EXPECT_EQ(p.failures.size(), 2u);
  EXPECT_EQ(mirror_.status().registrations, 0u);
  local_.fail_registrations = false;
  p = mirror_.poll(at(0.5));
  EXPECT_EQ(p.registered, 2u);
  EXPECT_TRUE(p.failures.empty());
  EXPECT_EQ(local_.registrations, consensusAt("http://host:100/"));
  // A local master that is away during the link loss is cleaned up when it answers.
  peer_.answering = false;
  local_.answering = false;
  p = mirror_.poll(at(4));
  EXPECT_EQ(p.change, PeerLink::Change::went_down);
  EXPECT_EQ(p.failures.size(), 2u);
  local_.answering = true;
  p = mirror_.poll(at(4.5));
  EXPECT_EQ(p.unregistered, 2u);
  EXPECT_TRUE(local_.registrations.empty());
}

TEST_F(PeerMirrorTest, ClearRemovesEveryRegistration) {
  mirror_.poll(at(0));
  const PeerPoll p = mirror_.clear();
  EXPECT_EQ(p.unregistered, 2u);
  EXPECT_TRUE(local_.registrations.empty());
}
