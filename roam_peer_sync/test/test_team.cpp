#include "roam_peer_sync/master_address.h"
#include "roam_peer_sync/team.h"

#include <gtest/gtest.h>

using namespace roam::peer_sync;

TEST(MasterUri, ParsesHostAndPort) {
  const MasterAddress a = parseMasterUri("http://localhost:11311/");
  EXPECT_EQ(a.host, "localhost");
  EXPECT_EQ(a.port, 11311);
  const MasterAddress b = parseMasterUri("http://192.168.1.20:13001");
  EXPECT_EQ(b.host, "192.168.1.20");
  EXPECT_EQ(b.port, 13001);
}

TEST(MasterUri, RejectsMalformedUris) {
  for (const char* bad : {"localhost:11311", "https://a:1", "http://:11311", "http://host", "http://host:",
                          "http://host:0", "http://host:70000", "http://host:12a", "http://ho st:1", ""})
    EXPECT_THROW(parseMasterUri(bad), std::invalid_argument) << bad;
}

namespace {

std::string errorOf(const std::vector<TeamMember>& team, const std::string& self) {
  try {
    peersOf(team, self);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Team, PeersAreTheOthersInTeamOrder) {
  const std::vector<TeamMember> team{
      {"robot3", "http://a:3"}, {"robot1", "http://a:1"}, {"robot2", "http://a:2"}};
  const std::vector<TeamMember> peers = peersOf(team, "robot1");
  ASSERT_EQ(peers.size(), 2u);
  EXPECT_EQ(peers[0].id, "robot3");
  EXPECT_EQ(peers[1].id, "robot2");
  EXPECT_EQ(peers[1].master_uri, "http://a:2");
}

TEST(Team, BadTeamsAreNamed) {
  const TeamMember r1{"robot1", "http://a:1"};
  EXPECT_NE(errorOf({r1}, "robot9").find("own robot id 'robot9' is not in the team"), std::string::npos);
  EXPECT_NE(errorOf({r1, {"robot1", "http://a:2"}}, "robot1").find("listed twice"), std::string::npos);
  EXPECT_NE(errorOf({r1, {"robot2", "http://a:1"}}, "robot1").find("http://a:1 is listed twice"), std::string::npos);
  EXPECT_NE(errorOf({r1, {"robot2", "a:2"}}, "robot1").find("robot 'robot2': master URI 'a:2'"), std::string::npos);
  EXPECT_NE(errorOf({r1, {"robot/2", "http://a:2"}}, "robot1").find("not a plain ROS name"), std::string::npos);
  EXPECT_NE(errorOf({r1, {"", "http://a:2"}}, "robot1").find("not a plain ROS name"), std::string::npos);
  EXPECT_EQ(errorOf({r1}, "robot1"), "");
}
