// The roam messages over real TCPROS connections (run under rostest, which starts
// its own master): a latched SemanticOctomap topic and the GetSemanticOctomap service.
#include <roam/GetSemanticOctomap.h>
#include <roam/SemanticOctomap.h>

#include "expect_same_map.h"

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <atomic>
#include <cstdint>

namespace {

roam::SemanticOctomap makeMap() {
  roam::SemanticOctomap m;
  m.header.stamp = ros::Time(42, 7);
  m.header.frame_id = "world";
  m.robot_id = "robot1";
  m.map_version = 9;
  m.resolution = 0.2;
  m.num_stored_classes = 3;
  m.codec = "roam_semantic_v2";
  m.is_delta = false;
  m.data.resize(1 << 20);  // 1 MiB: several TCP segments
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<uint8_t>(i * 31 + 5);
  m.uncompressed_size = static_cast<uint32_t>(m.data.size());
  return m;
}

TEST(SemanticOctomapTransport, LatchedTopic) {
  ros::NodeHandle nh("~");
  const roam::SemanticOctomap sent = makeMap();
  ros::Publisher pub = nh.advertise<roam::SemanticOctomap>("semantic_map", 1, /*latch=*/true);
  pub.publish(sent);

  roam::SemanticOctomap received;
  std::atomic<bool> got{false};
  ros::Subscriber sub = nh.subscribe<roam::SemanticOctomap>(
      "semantic_map", 1, [&](const roam::SemanticOctomap::ConstPtr& msg) {
        if (!got) received = *msg;
        got = true;
      });

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!got && ros::ok() && ros::WallTime::now() < deadline) ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(got) << "no SemanticOctomap received within 20 s";
  expectSameMap(sent, received);
}

TEST(SemanticOctomapTransport, GetSemanticOctomapService) {
  ros::NodeHandle nh("~");
  const roam::SemanticOctomap stored = makeMap();
  ros::ServiceServer server = nh.advertiseService<roam::GetSemanticOctomap::Request,
                                                  roam::GetSemanticOctomap::Response>(
      "get_map", [&](roam::GetSemanticOctomap::Request&, roam::GetSemanticOctomap::Response& res) {
        res.map = stored;
        return true;
      });

  ASSERT_TRUE(ros::service::waitForService(nh.resolveName("get_map"), ros::Duration(20.0)));
  roam::GetSemanticOctomap srv;
  ASSERT_TRUE(ros::service::call(nh.resolveName("get_map"), srv));
  expectSameMap(stored, srv.response.map);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_msgs_transport_test");
  ros::AsyncSpinner spinner(2);  // callbacks run while the test thread waits
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
