// roam/PathFollower's ~pause end to end (test/path_follower.test): the follower drives
// roam/SimRobot along a straight corridor path; paused, the base stands (the distance
// it reports driven stays put) while a new path is still taken; resumed, it drives on
// to that path's end. The simulator's own pose in tf says where the base is.
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <roam/FollowerStatus.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "ros_test_support.h"

namespace {

const std::string kNs = "/robot1";

/// Poses every 0.2 m along the corridor (y = 0) from x = 0 to `to`, in the world frame.
nav_msgs::Path corridorPath(double to, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = "world";
  path.header.stamp = stamp;
  for (double x = 0.0; x <= to + 1e-9; x += 0.2) {
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose.position.x = x;
    p.pose.orientation.w = 1.0;
    path.poses.push_back(p);
  }
  return path;
}

class PathFollower : public ::testing::Test {
 protected:
  PathFollower() : tf_listener_(tf_buffer_), spinner_(1) {
    path_pub_ = nh_.advertise<nav_msgs::Path>(kNs + "/planned_path", 1, true);
    status_sub_ = nh_.subscribe<roam::FollowerStatus>(kNs + "/follower_status", 10,
                                                      [this](const roam::FollowerStatus::ConstPtr& m) {
                                                        std::lock_guard<std::mutex> lock(mutex_);
                                                        status_ = m;
                                                      });
    spinner_.start();
  }

  roam::FollowerStatus::ConstPtr status() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

  /// The base's x in the world (the simulator's tf); NaN without one.
  double baseX() {
    try {
      return tf_buffer_.lookupTransform("world", kNs.substr(1) + "/base_link", ros::Time(0)).transform.translation.x;
    } catch (const tf2::TransformException&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }

  bool pause(bool on, std::string* message = nullptr) {
    std_srvs::SetBool srv;
    srv.request.data = on;
    if (!ros::service::call(kNs + "/path_follower/pause", srv) || !srv.response.success) return false;
    if (message) *message = srv.response.message;
    return true;
  }

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::AsyncSpinner spinner_;
  ros::Publisher path_pub_;
  ros::Subscriber status_sub_;
  std::mutex mutex_;
  roam::FollowerStatus::ConstPtr status_;
};

TEST_F(PathFollower, StandsWhilePausedAndDrivesOnWhenResumed) {
  ASSERT_TRUE(ros::service::waitForService(kNs + "/path_follower/pause", ros::Duration(60.0)));
  ASSERT_TRUE(roam::test::waitFor([&] { return status() && std::isfinite(baseX()); }, 30.0))
      << "no follower_status or no pose of the base";
  const double start_x = baseX();
  path_pub_.publish(corridorPath(2.0, ros::Time::now()));
  ASSERT_TRUE(roam::test::waitFor([&] { return baseX() > start_x + 0.5; }, 15.0))
      << "the base did not drive along the path: x " << baseX();

  std::string message;
  ASSERT_TRUE(pause(true, &message));
  EXPECT_EQ(message, "paused: the base stands");
  ASSERT_TRUE(roam::test::waitFor([&] { return status()->paused; }, 2.0));
  EXPECT_EQ(status()->state, roam::FollowerStatus::FOLLOWING);
  ros::WallDuration(0.5).sleep();  // the last command's motion ends
  const double paused_x = baseX();
  const double travelled = status()->travelled_m;
  EXPECT_LT(paused_x, start_x + 1.8) << "the pause came too late to show anything";
  // A new path while paused: taken (its stamp reported), not driven.
  const nav_msgs::Path longer = corridorPath(3.0, ros::Time::now());
  path_pub_.publish(longer);
  EXPECT_TRUE(roam::test::waitFor([&] { return status()->path_stamp == longer.header.stamp; }, 2.0));
  ros::WallDuration(2.0).sleep();
  EXPECT_NEAR(baseX(), paused_x, 0.01) << "the base moved while paused";
  EXPECT_NEAR(status()->travelled_m, travelled, 0.01);
  EXPECT_GT(status()->remaining_m, 0.5) << "paused, the path left is what it was when the base stopped";
  ASSERT_TRUE(pause(true, &message));
  EXPECT_EQ(message, "already paused");

  ASSERT_TRUE(pause(false, &message));
  EXPECT_EQ(message, "resumed");
  EXPECT_TRUE(roam::test::waitFor([&] { return status()->state == roam::FollowerStatus::REACHED; }, 20.0))
      << "not at the end of the new path after resuming: x " << baseX();
  EXPECT_FALSE(status()->paused);
  EXPECT_NEAR(baseX(), 3.0, 0.3);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_path_follower_test");
  return RUN_ALL_TESTS();
}
