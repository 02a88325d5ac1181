// Round trips of the roam messages through ros::serialization: every field must
// come back unchanged and the wire size must be the one the .msg definition implies.
#include <roam/BoundingBoxQuery.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/LedgerMessage.h>
#include <roam/LoadMap.h>
#include <roam/SaveMap.h>
#include <roam/RobotPoseMessage.h>
#include <roam/SemanticOctomap.h>
#include <roam/TeamPlanMessage.h>

#include "expect_same_map.h"

#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

namespace ser = ros::serialization;

// Serializes msg, checks the stream is filled exactly, and deserializes it again.
template <typename T>
T roundTrip(const T& msg, std::vector<uint8_t>* wire) {
  const uint32_t length = ser::serializationLength(msg);
  wire->assign(length, 0xAB);
  ser::OStream out(wire->data(), length);
  ser::serialize(out, msg);
  EXPECT_EQ(out.getLength(), 0u) << "serialize() did not fill the serializationLength() bytes";

  T back;
  ser::IStream in(wire->data(), length);
  ser::deserialize(in, back);
  EXPECT_EQ(in.getLength(), 0u) << "deserialize() did not consume every byte";
  return back;
}

// ROS wire size of a string: uint32 length prefix + characters.
uint32_t wireSize(const std::string& s) { return 4 + static_cast<uint32_t>(s.size()); }

roam::SemanticOctomap makeMap(std::size_t payload_bytes) {
  roam::SemanticOctomap m;
  m.header.seq = 17;
  m.header.stamp = ros::Time(1234, 567890);
  m.header.frame_id = "world";
  m.robot_id = "robot2";
  m.map_version = 0x0123456789ABCDEFull;  // needs all 64 bits
  m.resolution = 0.2;
  m.num_stored_classes = 3;
  m.codec = "roam_semantic_v2";
  m.is_delta = true;
  m.is_predicted = true;
  m.uncompressed_size = 4000000000u;  // needs all 32 bits
  m.data.resize(payload_bytes);
  for (std::size_t i = 0; i < payload_bytes; ++i) m.data[i] = static_cast<uint8_t>((i * 7 + 3) % 256);
  return m;
}

// Exact wire size of SemanticOctomap per its .msg: Header (seq, stamp, frame_id),
// robot_id, uint64, float64, uint8, codec, 2 x bool, uint32, uint8[] (length + bytes).
uint32_t expectedWireSize(const roam::SemanticOctomap& m) {
  return 4 + 8 + wireSize(m.header.frame_id) + wireSize(m.robot_id) + 8 + 8 + 1 + wireSize(m.codec) + 2 + 4 + 4 +
         static_cast<uint32_t>(m.data.size());
}

TEST(SemanticOctomapMsg, TypeName) {
  EXPECT_STREQ(ros::message_traits::datatype<roam::SemanticOctomap>(), "roam/SemanticOctomap");
  EXPECT_TRUE(ros::message_traits::hasHeader<roam::SemanticOctomap>());
}

TEST(SemanticOctomapMsg, RoundTripWithPayload) {
  const roam::SemanticOctomap sent = makeMap(1000);
  std::vector<uint8_t> wire;
  const roam::SemanticOctomap got = roundTrip(sent, &wire);

  EXPECT_EQ(ser::serializationLength(sent), expectedWireSize(sent));
  EXPECT_EQ(wire.size(), expectedWireSize(sent));
  expectSameMap(sent, got);
  EXPECT_EQ(got.header.seq, 17u);
  EXPECT_EQ(got.header.frame_id, "world");
  EXPECT_EQ(got.map_version, 0x0123456789ABCDEFull);
  EXPECT_DOUBLE_EQ(got.resolution, 0.2);
  EXPECT_EQ(got.num_stored_classes, 3);
  EXPECT_EQ(got.codec, "roam_semantic_v2");
  EXPECT_TRUE(got.is_delta);
  EXPECT_TRUE(got.is_predicted);
  EXPECT_EQ(got.uncompressed_size, 4000000000u);

  // The payload is the last field: its bytes end the message, after a uint32 length.
  ASSERT_GE(wire.size(), 1004u);
  uint32_t payload_length = 0;
  std::memcpy(&payload_length, &wire[wire.size() - 1004], 4);  // ROS wire is little-endian
  EXPECT_EQ(payload_length, 1000u);
  EXPECT_EQ(0, std::memcmp(&wire[wire.size() - 1000], sent.data.data(), 1000));
}

TEST(SemanticOctomapMsg, RoundTripFullMapWithoutPayload) {
  roam::SemanticOctomap sent = makeMap(0);
  sent.is_delta = false;
  sent.is_predicted = false;
  sent.uncompressed_size = 0;
  sent.header.frame_id.clear();
  std::vector<uint8_t> wire;
  const roam::SemanticOctomap got = roundTrip(sent, &wire);
  EXPECT_EQ(wire.size(), expectedWireSize(sent));
  expectSameMap(sent, got);
  EXPECT_FALSE(got.is_delta);
  EXPECT_TRUE(got.data.empty());
}

TEST(GetSemanticOctomapSrv, ResponseRoundTrip) {
  EXPECT_STREQ(ros::service_traits::datatype<roam::GetSemanticOctomap>(), "roam/GetSemanticOctomap");

  roam::GetSemanticOctomap::Request request;
  EXPECT_EQ(ser::serializationLength(request), 0u);  // the request is empty

  roam::GetSemanticOctomap::Response sent;
  sent.map = makeMap(1000);
  sent.map.is_delta = false;
  std::vector<uint8_t> wire;
  const roam::GetSemanticOctomap::Response got = roundTrip(sent, &wire);
  EXPECT_EQ(wire.size(), expectedWireSize(sent.map));  // the response is exactly one map
  expectSameMap(sent.map, got.map);
}

TEST(MapFileSrvs, SaveAndLoadRoundTrip) {
  roam::SaveMap::Request save;
  save.path = "/tmp/roam map.ot";
  std::vector<uint8_t> wire;
  EXPECT_EQ(roundTrip(save, &wire).path, save.path);
  EXPECT_EQ(wire.size(), wireSize(save.path));

  roam::LoadMap::Request load;
  load.path = "maps/village.ot";
  EXPECT_EQ(roundTrip(load, &wire).path, load.path);

  roam::LoadMap::Response response;
  response.success = true;
  response.message = "read 1234 voxels";
  const roam::LoadMap::Response got = roundTrip(response, &wire);
  EXPECT_EQ(wire.size(), 1 + wireSize(response.message));
  EXPECT_TRUE(got.success);
  EXPECT_EQ(got.message, response.message);
}

TEST(BoundingBoxQuerySrv, RequestRoundTrip) {
  roam::BoundingBoxQuery::Request sent;
  sent.min.x = -1.5;
  sent.min.y = -2.25;
  sent.min.z = 0.0;
  sent.max.x = 3.0;
  sent.max.y = 4.125;
  sent.max.z = 2.0;
  std::vector<uint8_t> wire;
  const roam::BoundingBoxQuery::Request got = roundTrip(sent, &wire);
  EXPECT_EQ(wire.size(), 6u * 8u);  // two geometry_msgs/Point, three float64 each
  EXPECT_EQ(got.min.x, sent.min.x);
  EXPECT_EQ(got.min.y, sent.min.y);
  EXPECT_EQ(got.min.z, sent.min.z);
  EXPECT_EQ(got.max.x, sent.max.x);
  EXPECT_EQ(got.max.y, sent.max.y);
  EXPECT_EQ(got.max.z, sent.max.z);

  roam::BoundingBoxQuery::Response response;
  response.success = false;
  response.message = "min > max";
  const roam::BoundingBoxQuery::Response back = roundTrip(response, &wire);
  EXPECT_FALSE(back.success);
  EXPECT_EQ(back.message, "min > max");
}

// The consensus node's messages (roam/Consensus): fixed-size fields, no padding, so the
// wire size is exactly what the .msg definitions imply.
TEST(ConsensusMsgs, TeamPlanRoundTrip) {
  roam::TeamPlanMessage sent;
  sent.header.frame_id = "world";
  sent.robot_id = "robot3";
  sent.round = 0x0102030405060708ull;
  sent.iteration = 19;
  sent.robots = 2;
  sent.horizon = 3;
  sent.poses.assign(6 * 7, 0.0f);
  for (size_t i = 0; i < 6; ++i) {
    sent.poses[7 * i] = 0.5f * i;   // x
    sent.poses[7 * i + 6] = 1.0f;   // qw
  }
  std::vector<uint8_t> wire;
  const roam::TeamPlanMessage got = roundTrip(sent, &wire);
  // Header, robot_id, uint64, 3 x uint32, float32[] (length + 7 float32 a pose).
  EXPECT_EQ(wire.size(), 4u + 8u + wireSize("world") + wireSize("robot3") + 8u + 12u + 4u + 6u * 28u);
  EXPECT_EQ(got.round, sent.round);
  EXPECT_EQ(got.iteration, 19u);
  ASSERT_EQ(got.poses.size(), 42u);
  EXPECT_EQ(got.poses[35], 2.5f);
  EXPECT_EQ(got.poses[41], 1.0f);
}

TEST(ConsensusMsgs, LedgerAndPoseRoundTrip) {
  roam::LedgerMessage sent;
  sent.robot_id = "robot1";
  sent.entries.resize(3);
  sent.entries[2].epoch = 0xFFFFFFFFFFFFFFF0ull;
  sent.entries[2].sequence = 41;
  sent.entries[2].round = 7;
  sent.entries[2].status = roam::LedgerEntryMessage::PLANNING;
  sent.full_map_from = {"robot3"};
  sent.team_mean_round = 359611001ull;
  std::vector<uint8_t> wire;
  const roam::LedgerMessage got = roundTrip(sent, &wire);
  EXPECT_EQ(wire.size(), 4u + 8u + wireSize("") + wireSize("robot1") + 4u + 3u * 25u + 4u + wireSize("robot3") + 8u);
  EXPECT_EQ(got.full_map_from, std::vector<std::string>{"robot3"});
  EXPECT_EQ(got.team_mean_round, 359611001ull);
  ASSERT_EQ(got.entries.size(), 3u);
  EXPECT_EQ(got.entries[2].epoch, sent.entries[2].epoch);
  EXPECT_EQ(got.entries[2].sequence, 41u);
  EXPECT_EQ(got.entries[2].round, 7u);
  EXPECT_EQ(got.entries[2].status, roam::LedgerEntryMessage::PLANNING);

  roam::RobotPoseMessage pose;
  pose.robot_id = "robot2";
  pose.pose.position.y = -3.25;
  const roam::RobotPoseMessage back = roundTrip(pose, &wire);
  EXPECT_EQ(wire.size(), 4u + 8u + wireSize("") + wireSize("robot2") + 56u);
  EXPECT_EQ(back.pose.position.y, -3.25);
}

}  // namespace
