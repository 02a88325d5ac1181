#include "roam_peer_sync/topic_filter.h"

#include <gtest/gtest.h>

using roam::peer_sync::defaultTopicPatterns;
using roam::peer_sync::globMatch;
using roam::peer_sync::TopicFilter;

TEST(GlobMatch, StarStaysWithinOneSegment) {
  EXPECT_TRUE(globMatch("/robot2/roam/*_out", "/robot2/roam/map_out"));
  EXPECT_TRUE(globMatch("/robot2/roam/*_out", "/robot2/roam/_out"));
  EXPECT_TRUE(globMatch("/a/*", "/a/b"));
  EXPECT_TRUE(globMatch("/a/*x*y", "/a/zxzzy"));
  EXPECT_TRUE(globMatch("/exact", "/exact"));
  EXPECT_FALSE(globMatch("/robot2/roam/*_out", "/robot2/roam/map_outx"));
  EXPECT_FALSE(globMatch("/robot2/roam/*_out", "/robot2/roam/sub/map_out"));
  EXPECT_FALSE(globMatch("/a/*", "/a/b/c"));
  EXPECT_FALSE(globMatch("/exact", "/exact2"));
  EXPECT_FALSE(globMatch("/exact2", "/exact"));
  EXPECT_FALSE(globMatch("", "/a"));
}

class TopicFilterTest : public ::testing::Test {
 protected:
  const std::vector<std::string> team{"robot1", "robot2", "robot3"};
};

TEST_F(TopicFilterTest, DefaultPatternTakesThePeersConsensusOutputs) {
  const TopicFilter f(defaultTopicPatterns(), team);
  EXPECT_TRUE(f.accepts("robot2", "/robot2/roam/map_out"));
  EXPECT_TRUE(f.accepts("robot2", "/robot2/roam/ledger_out"));
  EXPECT_TRUE(f.accepts("robot3", "/robot3/roam/plan_out"));
  EXPECT_FALSE(f.accepts("robot2", "/robot2/roam/map_in"));
  EXPECT_FALSE(f.accepts("robot2", "/robot2/semantic_octomap"));
  // robot2's master may hold robot3's topics (its mirror of robot3): taken from robot3 only.
  EXPECT_FALSE(f.accepts("robot2", "/robot3/roam/map_out"));
}

TEST_F(TopicFilterTest, NeverOwnTopicsNorOtherRobotsNorInfrastructure) {
  const TopicFilter f({"/*", "/*/*", "/*/*/*", "/*/roam/*_out", "/rosout"}, team);
  EXPECT_FALSE(f.accepts("robot2", "/robot1/roam/map_out"));  // own topic, mirrored by robot2
  EXPECT_FALSE(f.accepts("robot2", "/robot3/roam/map_out"));
  for (const char* t : {"/rosout", "/rosout_agg", "/tf", "/tf_static", "/robot2/manager/bond", "/bond"})
    EXPECT_FALSE(f.accepts("robot2", t)) << t;
  EXPECT_TRUE(f.accepts("robot2", "/robot2/roam/map_out"));
  EXPECT_TRUE(f.accepts("robot2", "/team_chat"));  // outside every robot's namespace
  EXPECT_TRUE(f.accepts("robot2", "/robot2/tf_debug"));
}

TEST_F(TopicFilterTest, PeerPlaceholderIsReplacedEverywhere) {
  const TopicFilter f({"/<peer>/x/<peer>_*"}, team);
  EXPECT_TRUE(f.accepts("robot2", "/robot2/x/robot2_a"));
  EXPECT_FALSE(f.accepts("robot2", "/robot2/x/robot3_a"));
  EXPECT_FALSE(f.accepts("robot3", "/robot2/x/robot2_a"));
}
