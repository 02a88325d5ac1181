#include "roam_peer_sync/master_answers.h"

#include <gtest/gtest.h>

using namespace roam::peer_sync;
using XmlRpc::XmlRpcValue;

namespace {

// A value from its XML-RPC text, as a master would send it.
XmlRpcValue xml(const std::string& value) {
  int offset = 0;
  XmlRpcValue v;
  EXPECT_TRUE(v.fromXml("<value>" + value + "</value>", &offset)) << value;
  return v;
}

std::string array(const std::vector<std::string>& values) {
  std::string s = "<array><data>";
  for (const std::string& v : values) s += "<value>" + v + "</value>";
  return s + "</data></array>";
}

std::string str(const std::string& s) { return "<string>" + s + "</string>"; }

std::string answer(int code, const std::string& value) {
  return array({"<i4>" + std::to_string(code) + "</i4>", str("message"), value});
}

}  // namespace

TEST(MasterAnswers, ValueOfASuccessfulAnswer) {
  const XmlRpcValue a = xml(answer(1, str("http://h:5/")));
  EXPECT_EQ(parseString(answerValue(a, "lookupNode"), "uri"), "http://h:5/");
}

TEST(MasterAnswers, ErrorCodesAndBadShapesThrow) {
  EXPECT_THROW(answerValue(xml(answer(-1, str(""))), "lookupNode"), MasterApiError);
  EXPECT_THROW(answerValue(xml(answer(0, str(""))), "lookupNode"), MasterApiError);
  EXPECT_THROW(answerValue(xml(str("nope")), "x"), MasterApiError);
  EXPECT_THROW(answerValue(xml(array({"<i4>1</i4>", str("m")})), "x"), MasterApiError);
  EXPECT_THROW(answerValue(xml(array({str("1"), str("m"), str("v")})), "x"), MasterApiError);
  try {
    answerValue(xml(array({"<i4>-1</i4>", str("unknown node [/x]"), "<i4>0</i4>"})), "lookupNode");
    FAIL();
  } catch (const MasterApiError& e) {
    EXPECT_NE(std::string(e.what()).find("lookupNode failed (code -1): unknown node [/x]"), std::string::npos);
  }
}

TEST(MasterAnswers, PublishersOfASystemState) {
  const std::string pubs = array({array({str("/robot2/roam/map_out"), array({str("/robot2/consensus"), str("/b")})}),
                                  array({str("/rosout"), array({str("/robot2/consensus")})})});
  const std::string subs = array({array({str("/rosout"), array({str("/rosout")})})});
  const TopicPublishers p = parsePublishers(xml(array({pubs, subs, array({})})));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.at("/robot2/roam/map_out"), (std::vector<std::string>{"/robot2/consensus", "/b"}));
  EXPECT_EQ(p.at("/rosout"), (std::vector<std::string>{"/robot2/consensus"}));
  EXPECT_TRUE(parsePublishers(xml(array({array({}), array({}), array({})}))).empty());
}

TEST(MasterAnswers, MalformedSystemStatesThrow) {
  const std::string empty = array({});
  for (const std::string& bad : {
           array({empty, empty}),                                          // no services part
           array({str("pubs"), empty, empty}),                             // publishers not a list
           array({array({str("/t")}), empty, empty}),                      // entry without nodes
           array({array({array({str("/t"), str("/n")})}), empty, empty}),  // nodes not a list
           array({array({array({"<i4>3</i4>", array({})})}), empty, empty}),       // topic not a string
           array({array({array({str("/t"), array({"<i4>3</i4>"})})}), empty, empty})  // node not a string
       })
    EXPECT_THROW(parsePublishers(xml(bad)), MasterApiError) << bad;
}

TEST(MasterAnswers, TopicTypes) {
  const TopicTypes t = parseTopicTypes(xml(array({array({str("/a"), str("std_msgs/String")}),
                                                  array({str("/b"), str("roam/SemanticOctomap")})})));
  EXPECT_EQ(t, (TopicTypes{{"/a", "std_msgs/String"}, {"/b", "roam/SemanticOctomap"}}));
  EXPECT_THROW(parseTopicTypes(xml(array({array({str("/a")})}))), MasterApiError);
  EXPECT_THROW(parseTopicTypes(xml(array({array({str("/a"), "<i4>1</i4>"})}))), MasterApiError);
  EXPECT_THROW(parseTopicTypes(xml(str("x"))), MasterApiError);
}
