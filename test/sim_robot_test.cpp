// roam/SimRobot end to end (test/sim_robot.test: launch/sim_robot.launch for robot1 in
// the office world, odom offset from the world by ~odom_offset_x/y/yaw). Checks
//  - depth (32FC1), labels (mono16), RGB (rgb8) and camera_info arrive at the camera's
//    size, in frame robot1/camera, with one stamp per frame; depth > 0 wherever a
//    pixel has a label and labels 0 where there is no return;
//  - tf world -> robot1/camera is available;
//  - cmd_vel (0.3 m/s, 0) for 2 s moves the ground-truth pose 0.6 m +- 0.1 along the
//    heading, and odom equals the ground truth seen from the odom frame;
//  - a NaN cmd_vel is dropped with an error on /rosout and counted on /diagnostics, and
//    the robot stays put; a huge one is clamped (and counted); a 1 kHz flood of NaN
//    commands is counted and survived.
// Every wait has a timeout, so a broken nodelet fails the test instead of hanging it.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>

#include "ros_test_support.h"
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace {

const std::string kNs = "/robot1";
const std::string kDiagnostics = "roam/SimRobot: robot1";  // its /diagnostics status
constexpr double kConnectTimeout = 40.0;  // [s] the world being built, the nodelet loading
constexpr double kLogTimeout = 5.0;       // [s] an error reaching /rosout
constexpr double kDiagnosticsTimeout = 3.0;  // [s] two /diagnostics periods and slack

using roam::test::waitFor;

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

Pose2 toPose2(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y,
          tf2::getYaw(tf2::Quaternion(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))};
}

double angleDiff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

/// One camera frame: the four messages with the same stamp.
struct CameraFrame {
  sensor_msgs::ImageConstPtr depth, labels, rgb;
  sensor_msgs::CameraInfoConstPtr info;
  bool complete() const { return depth && labels && rgb && info; }
};

class SimRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    pnh.param("odom_offset_x", offset_.x, 0.0);
    pnh.param("odom_offset_y", offset_.y, 0.0);
    pnh.param("odom_offset_yaw", offset_.yaw, 0.0);
    spinner_ = std::make_unique<ros::AsyncSpinner>(2);
    spinner_->start();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>(kNs + "/cmd_vel", 10);
    truth_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(kNs + "/ground_truth_pose", 10,
                                                           [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                             std::lock_guard<std::mutex> lock(mutex_);
                                                             truth_ = m;
                                                           });
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>(kNs + "/odom", 10, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      odom_ = m;
    });
    auto image = [this](sensor_msgs::ImageConstPtr CameraFrame::*field) {
      return [this, field](const sensor_msgs::Image::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        frames_[m->header.stamp].*field = m;
      };
    };
    depth_sub_ = nh_.subscribe<sensor_msgs::Image>(kNs + "/camera/depth/image", 5, image(&CameraFrame::depth));
    labels_sub_ = nh_.subscribe<sensor_msgs::Image>(kNs + "/camera/labels/image", 5, image(&CameraFrame::labels));
    rgb_sub_ = nh_.subscribe<sensor_msgs::Image>(kNs + "/camera/rgb/image", 5, image(&CameraFrame::rgb));
    info_sub_ = nh_.subscribe<sensor_msgs::CameraInfo>(kNs + "/camera/depth/camera_info", 5,
                                                       [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
                                                         std::lock_guard<std::mutex> lock(mutex_);
                                                         frames_[m->header.stamp].info = m;
                                                       });
    rosout_ = std::make_unique<roam::test::RosoutRecord>(nh_);
    diagnostics_ = std::make_unique<roam::test::DiagnosticsRecord>(nh_);
    ASSERT_TRUE(waitFor([this] { return latestTruth() && latestOdom() && cmd_pub_.getNumSubscribers() > 0; },
                        kConnectTimeout))
        << "no ground_truth_pose / odom from " << kNs << ", or nobody subscribes cmd_vel, within " << kConnectTimeout
        << " s";
  }

  void TearDown() override { spinner_->stop(); }

  geometry_msgs::PoseStamped::ConstPtr latestTruth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  nav_msgs::Odometry::ConstPtr latestOdom() {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_;
  }

  /// The newest frame whose four messages have all arrived.
  bool completeFrame(CameraFrame* out) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it)
      if (it->second.complete()) {
        *out = it->second;
        return true;
      }
    return false;
  }

  /// Commands a stop and waits until the base has stood still for half a second.
  bool standStill() {
    publishFor(geometry_msgs::Twist(), 0.3);
    return waitStopped(0.5, 10.0);
  }

  /// The base stands still and reports on /diagnostics: ready to count what comes next.
  ::testing::AssertionResult standsStillAndReports() {
    if (!standStill()) return ::testing::AssertionFailure() << "the base does not stand still";
    if (!waitFor([&] { return diagnostics_->has(kDiagnostics); }, kDiagnosticsTimeout))
      return ::testing::AssertionFailure() << "no '" << kDiagnostics << "' on /diagnostics";
    return ::testing::AssertionSuccess();
  }

  /// Waits until the base has stood still (zero odom twist) for `seconds`.
  bool waitStopped(double seconds, double timeout) {
    ros::WallTime still_since = ros::WallTime::now();
    return waitFor(
        [&] {
          const nav_msgs::Odometry::ConstPtr odom = latestOdom();
          if (!odom || odom->twist.twist.linear.x != 0.0 || odom->twist.twist.angular.z != 0.0)
            still_since = ros::WallTime::now();
          return (ros::WallTime::now() - still_since).toSec() >= seconds;
        },
        timeout);
  }

  void publishFor(const geometry_msgs::Twist& cmd, double seconds, double rate_hz = 20.0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      cmd_pub_.publish(cmd);
      ros::WallDuration(1.0 / rate_hz).sleep();
    }
  }

  /// Whether an ERROR (or FATAL) on /rosout from the simulator mentions `text`
  /// (waits up to kLogTimeout).
  bool errorLogged(const std::string& text) {
    return !rosout_
                ->waitForError(
                    0,
                    [&](const rosgraph_msgs::Log& m) {
                      return m.name.rfind(kNs + "/", 0) == 0 && m.msg.find(text) != std::string::npos;
                    },
                    kLogTimeout)
                .empty();
  }

  ros::NodeHandle nh_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  Pose2 offset_;
  ros::Publisher cmd_pub_;
  ros::Subscriber truth_sub_, odom_sub_, depth_sub_, labels_sub_, rgb_sub_, info_sub_;
  std::unique_ptr<roam::test::RosoutRecord> rosout_;
  std::unique_ptr<roam::test::DiagnosticsRecord> diagnostics_;
  std::mutex mutex_;
  geometry_msgs::PoseStamped::ConstPtr truth_;
  nav_msgs::Odometry::ConstPtr odom_;
  std::map<ros::Time, CameraFrame> frames_;
};

TEST_F(SimRobotTest, ImagesHaveTheDocumentedFormatAndOneStamp) {
  CameraFrame f;
  ASSERT_TRUE(waitFor([&] { return completeFrame(&f); }, kConnectTimeout))
      << "no depth + labels + rgb + camera_info with one stamp within " << kConnectTimeout << " s";
  const std::string frame = "robot1/camera";
  struct Expected {
    const sensor_msgs::Image* image;
    const char* encoding;
    uint32_t bytes_per_pixel;
  };
  for (const Expected& e : {Expected{f.depth.get(), "32FC1", 4}, Expected{f.labels.get(), "mono16", 2},
                            Expected{f.rgb.get(), "rgb8", 3}}) {
    EXPECT_EQ(e.image->encoding, e.encoding);
    EXPECT_EQ(e.image->width, 160u) << e.encoding;
    EXPECT_EQ(e.image->height, 120u) << e.encoding;
    EXPECT_EQ(e.image->step, 160u * e.bytes_per_pixel) << e.encoding;
    EXPECT_EQ(e.image->data.size(), 120u * 160u * e.bytes_per_pixel) << e.encoding;
    EXPECT_EQ(e.image->header.frame_id, frame) << e.encoding;
    EXPECT_EQ(e.image->header.stamp, f.info->header.stamp) << e.encoding;
  }
  EXPECT_EQ(f.info->header.frame_id, frame);
  EXPECT_EQ(f.info->width, 160u);
  EXPECT_EQ(f.info->height, 120u);
  EXPECT_GT(f.info->K[0], 0.0);
  EXPECT_GT(f.info->K[4], 0.0);
  EXPECT_DOUBLE_EQ(f.info->K[8], 1.0);
  EXPECT_DOUBLE_EQ(f.info->P[0], f.info->K[0]);
  EXPECT_DOUBLE_EQ(f.info->P[2], f.info->K[2]);
  EXPECT_DOUBLE_EQ(f.info->P[5], f.info->K[4]);
  EXPECT_DOUBLE_EQ(f.info->P[10], 1.0);

  ASSERT_EQ(f.depth->data.size(), 4 * f.labels->data.size() / 2);
  std::size_t labelled = 0, bad_depth = 0, label_without_return = 0;
  for (std::size_t i = 0; i < 160u * 120u; ++i) {
    float d;
    uint16_t l;
    std::memcpy(&d, &f.depth->data[4 * i], 4);
    std::memcpy(&l, &f.labels->data[2 * i], 2);
    if (l != 0) {
      ++labelled;
      if (!(d > 0.0f) || !std::isfinite(d)) ++bad_depth;
    } else if (d != 0.0f) {
      ++label_without_return;
    }
  }
  EXPECT_GT(labelled, 160u * 120u / 2) << "the office corridor should fill most of the image";
  EXPECT_EQ(bad_depth, 0u) << "labelled pixels without a positive depth";
  EXPECT_EQ(label_without_return, 0u) << "pixels with depth but label 0";
}

TEST_F(SimRobotTest, CameraTransformIsAvailable) {
  std::string error;
  EXPECT_TRUE(tf_buffer_.canTransform("world", "robot1/camera", ros::Time(0), ros::Duration(10.0), &error)) << error;
  // The optical frame looks forward (+x of the base, yaw 0) and sits above the floor.
  const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform("world", "robot1/camera", ros::Time(0));
  const tf2::Quaternion q(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w);
  const tf2::Vector3 optical_z = tf2::quatRotate(q, tf2::Vector3(0, 0, 1));
  EXPECT_GT(optical_z.x(), 0.9);
  EXPECT_GT(t.transform.translation.z, 0.1);
}

TEST_F(SimRobotTest, DrivesByCmdVelAndOdomAgreesWithGroundTruth) {
  ASSERT_TRUE(standStill()) << "the base does not stand still";
  const Pose2 start = toPose2(latestTruth()->pose);

  geometry_msgs::Twist forward;
  forward.linear.x = 0.3;
  publishFor(forward, 2.0);
  publishFor(geometry_msgs::Twist(), 0.5);
  ASSERT_TRUE(waitStopped(0.5, 10.0)) << "the base does not stop after a zero cmd_vel";

  const geometry_msgs::PoseStamped::ConstPtr truth = latestTruth();
  const nav_msgs::Odometry::ConstPtr odom = latestOdom();
  const Pose2 end = toPose2(truth->pose);
  const double dx = end.x - start.x, dy = end.y - start.y;
  const double along = dx * std::cos(start.yaw) + dy * std::sin(start.yaw);
  const double across = -dx * std::sin(start.yaw) + dy * std::cos(start.yaw);
  RecordProperty("moved_along_m", std::to_string(along));  // in the test's result XML
  RecordProperty("moved_across_m", std::to_string(across));
  EXPECT_NEAR(along, 0.6, 0.1);
  EXPECT_NEAR(across, 0.0, 0.02);
  EXPECT_NEAR(angleDiff(end.yaw, start.yaw), 0.0, 0.01);
  EXPECT_EQ(truth->header.frame_id, "world");
  EXPECT_EQ(odom->header.frame_id, "robot1/odom");
  EXPECT_EQ(odom->child_frame_id, "robot1/base_link");

  // odom pose = (world -> odom offset)^-1 * ground truth.
  const double c = std::cos(offset_.yaw), s = std::sin(offset_.yaw);
  const double rx = end.x - offset_.x, ry = end.y - offset_.y;
  const Pose2 expected{c * rx + s * ry, -s * rx + c * ry, end.yaw - offset_.yaw};
  const Pose2 o = toPose2(odom->pose.pose);
  EXPECT_NEAR(o.x, expected.x, 1e-3);
  EXPECT_NEAR(o.y, expected.y, 1e-3);
  EXPECT_NEAR(angleDiff(o.yaw, expected.yaw), 0.0, 1e-3);

  // The same through tf: world -> robot1/base_link is the ground truth.
  std::string error;
  ASSERT_TRUE(tf_buffer_.canTransform("world", "robot1/base_link", truth->header.stamp, ros::Duration(5.0), &error))
      << error;
  const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform("world", "robot1/base_link", truth->header.stamp);
  EXPECT_NEAR(t.transform.translation.x, end.x, 1e-3);
  EXPECT_NEAR(t.transform.translation.y, end.y, 1e-3);
}

TEST_F(SimRobotTest, NanCmdVelIsDroppedWithAnError) {
  ASSERT_TRUE(standsStillAndReports());
  const Pose2 before = toPose2(latestTruth()->pose);
  const uint64_t dropped = diagnostics_->count(kDiagnostics, "dropped cmd_vel: not finite");

  geometry_msgs::Twist nan;
  nan.linear.x = std::numeric_limits<double>::quiet_NaN();
  nan.angular.z = 0.2;
  publishFor(nan, 1.0);
  EXPECT_TRUE(errorLogged("cmd_vel"))
      << "no ROS error naming cmd_vel on /rosout within " << kLogTimeout << " s";
  const Pose2 after = toPose2(latestTruth()->pose);
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  EXPECT_NEAR(angleDiff(after.yaw, before.yaw), 0.0, 1e-9);
  EXPECT_TRUE(std::isfinite(after.x) && std::isfinite(after.y) && std::isfinite(after.yaw));
  EXPECT_TRUE(diagnostics_->waitAbove(kDiagnostics, "dropped cmd_vel: not finite", dropped, kDiagnosticsTimeout))
      << "the NaN commands are not counted on /diagnostics";
}

TEST_F(SimRobotTest, HugeCmdVelIsClampedAndCounted) {
  ASSERT_TRUE(standsStillAndReports());
  const std::string counter = "dropped cmd_vel: beyond the speed limits, clamped";
  const uint64_t clamped = diagnostics_->count(kDiagnostics, counter);
  const Pose2 before = toPose2(latestTruth()->pose);
  geometry_msgs::Twist huge;
  huge.linear.x = 1e9;
  const double seconds = 0.3;
  publishFor(huge, seconds);
  ASSERT_TRUE(standStill()) << "the base does not stop after a huge command";
  const Pose2 after = toPose2(latestTruth()->pose);
  // ~max_linear_speed (1 m/s by default) reached at 1 m/s^2: far less than 1 m in 0.3 s
  // plus the stop, and nowhere near 1e9 m/s.
  EXPECT_TRUE(std::isfinite(after.x) && std::isfinite(after.y));
  EXPECT_LT(std::hypot(after.x - before.x, after.y - before.y), 1.0);
  EXPECT_TRUE(diagnostics_->waitAbove(kDiagnostics, counter, clamped, kDiagnosticsTimeout))
      << "the clamped commands are not counted on /diagnostics";
}

TEST_F(SimRobotTest, FloodOfNanCmdVelIsCountedAndSurvived) {
  ASSERT_TRUE(standsStillAndReports());
  const std::string counter = "dropped cmd_vel: not finite";
  const uint64_t dropped = diagnostics_->count(kDiagnostics, counter);
  const Pose2 before = toPose2(latestTruth()->pose);
  geometry_msgs::Twist nan;
  nan.angular.z = std::numeric_limits<double>::quiet_NaN();
  publishFor(nan, 1.0, 1000.0);
  EXPECT_TRUE(diagnostics_->waitAbove(kDiagnostics, counter, dropped + 100, kDiagnosticsTimeout))
      << "fewer than 100 of ~1000 flooded commands were counted";
  const Pose2 after = toPose2(latestTruth()->pose);
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  // Still driven: a good command moves it.
  geometry_msgs::Twist turn;
  turn.angular.z = 0.5;
  publishFor(turn, 0.5);
  EXPECT_GT(std::fabs(angleDiff(toPose2(latestTruth()->pose).yaw, after.yaw)), 0.02) << "no longer driven by cmd_vel";
  EXPECT_TRUE(standStill());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_sim_robot_test");
  return RUN_ALL_TESTS();
}
