// roam/AprilTagAligner in the simulator (test/april_tag_aligner.test: three robots with
// wrong odom offsets and no world -> odom of their own). Checks
//  - every robot that sees the tag becomes `aligned`, and its world -> base_link through
//    the aligner's tf agrees with the simulator's ground truth within 5 cm / 2 deg,
//    where odom -> base_link alone (no alignment) is off by far more;
//  - the estimate follows the robot when it drives (odom carries it);
//  - ~realign drops the estimate (`aligned` false) and aligns again from new sightings;
//  - the robot that does not see the tag publishes no world -> odom, stays unaligned
//    and says why in a throttled warning.
// Measured numbers (time to alignment, errors) are printed for the README.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ros_test_support.h"

namespace {

using roam::test::waitFor;

constexpr double kStartupTimeout = 60.0;  // [s] worlds built, nodelets loaded, N sightings
constexpr double kMaxPositionError = 0.05;  // [m]
constexpr double kMaxAngleError = 2.0 * M_PI / 180.0;

struct PoseError {
  double position = 0, angle = 0;
};

PoseError difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return {(a.translation() - b.translation()).norm(), Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle()};
}

/// What the test sees of one robot: ground truth and the aligner's `aligned`.
struct RobotView {
  std::mutex mutex;
  geometry_msgs::PoseStampedConstPtr truth;
  std::vector<bool> aligned;  // every message on `aligned`, in order
  ros::Subscriber truth_sub, aligned_sub;
};

class Team {
 public:
  Team() : tf_listener_(tf_buffer_, nh_), rosout_(nh_) {
    ros::NodeHandle pnh("~");
    pnh.getParam("aligned_robots", aligned_robots);
    pnh.getParam("blind_robot", blind_robot);
    pnh.getParam("log_period", log_period);
    std::vector<std::string> all = aligned_robots;
    all.push_back(blind_robot);
    for (const std::string& id : all) {
      auto& view = views_[id];
      view = std::make_unique<RobotView>();
      RobotView* v = view.get();
      v->truth_sub = nh_.subscribe<geometry_msgs::PoseStamped>(
          "/" + id + "/ground_truth_pose", 10, [v](const geometry_msgs::PoseStamped::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(v->mutex);
            v->truth = m;
          });
      v->aligned_sub = nh_.subscribe<std_msgs::Bool>("/" + id + "/aligned", 10, [v](const std_msgs::Bool::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(v->mutex);
        v->aligned.push_back(m->data);
      });
    }
    spinner_.start();
    start_ = ros::WallTime::now();
  }

  std::vector<std::string> aligned_robots;
  std::string blind_robot;
  double log_period = 5.0;

  /// The latest message on robot `id`'s `aligned`; false before any.
  bool aligned(const std::string& id) {
    RobotView& v = *views_.at(id);
    std::lock_guard<std::mutex> lock(v.mutex);
    return !v.aligned.empty() && v.aligned.back();
  }
  size_t alignedMessages(const std::string& id) {
    RobotView& v = *views_.at(id);
    std::lock_guard<std::mutex> lock(v.mutex);
    return v.aligned.size();
  }
  bool waitAligned(const std::string& id, double seconds) {
    return waitFor([&] { return aligned(id); }, seconds);
  }

  std::optional<Eigen::Isometry3d> truth(const std::string& id) {
    RobotView& v = *views_.at(id);
    std::lock_guard<std::mutex> lock(v.mutex);
    if (!v.truth) return std::nullopt;
    Eigen::Isometry3d t;
    tf2::fromMsg(v.truth->pose, t);
    return t;
  }

  /// tf parent -> child at the latest common time.
  std::optional<Eigen::Isometry3d> tf(const std::string& parent, const std::string& child) {
    try {
      return tf2::transformToEigen(tf_buffer_.lookupTransform(parent, child, ros::Time(0)));
    } catch (const tf2::TransformException&) {
      return std::nullopt;
    }
  }

  /// The aligned world -> base_link against the ground truth, both taken now (the
  /// robot stands still, so their stamps need not match).
  std::optional<PoseError> alignmentError(const std::string& id) {
    const auto estimate = tf("world", id + "/base_link");
    const auto real = truth(id);
    if (!estimate || !real) return std::nullopt;
    return difference(*estimate, *real);
  }

  void drive(const std::string& id, double v, double seconds) {
    ros::Publisher pub = nh_.advertise<geometry_msgs::Twist>("/" + id + "/cmd_vel", 10);
    geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      pub.publish(cmd);
      ros::WallDuration(0.05).sleep();
    }
    pub.publish(geometry_msgs::Twist());
    ros::WallDuration(0.5).sleep();  // stopped, and the last tf has arrived
  }

  double secondsSinceStart() const { return (ros::WallTime::now() - start_).toSec(); }
  ros::NodeHandle& nh() { return nh_; }
  roam::test::RosoutRecord& rosout() { return rosout_; }

 private:
  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  roam::test::RosoutRecord rosout_;
  std::map<std::string, std::unique_ptr<RobotView>> views_;
  ros::WallTime start_;
};

Team* team = nullptr;

TEST(AprilTagAligner, RobotsThatSeeTheTagAlignToTheGroundTruth) {
  ASSERT_FALSE(team->aligned_robots.empty());
  for (const std::string& id : team->aligned_robots) {
    SCOPED_TRACE(id);
    ASSERT_TRUE(team->waitAligned(id, kStartupTimeout)) << id << " not aligned within " << kStartupTimeout << " s";
    std::printf("%s aligned %.1f s after the test started\n", id.c_str(), team->secondsSinceStart());
    // The tf arrives with `aligned`; give the listener a moment.
    ASSERT_TRUE(waitFor([&] { return bool(team->alignmentError(id)); }, 5.0)) << "no tf world -> " << id << "/base_link";
    const PoseError e = *team->alignmentError(id);
    std::printf("%s world -> base_link error %.4f m, %.3f deg\n", id.c_str(), e.position, e.angle * 180 / M_PI);
    EXPECT_LT(e.position, kMaxPositionError);
    EXPECT_LT(e.angle, kMaxAngleError);
    // Without the aligner the odom frame would be taken for the world: the offsets of
    // the launch file put that far off, so the check above can fail.
    const auto odom_T_base = team->tf(id + "/odom", id + "/base_link");
    ASSERT_TRUE(odom_T_base);
    const PoseError unaligned = difference(*odom_T_base, *team->truth(id));
    EXPECT_GT(unaligned.position, 0.5) << "the test's odom offset of " << id << " is too small to prove anything";
  }
}

TEST(AprilTagAligner, TheAlignedEstimateFollowsTheRobotWhenItDrives) {
  const std::string id = team->aligned_robots.front();
  ASSERT_TRUE(team->waitAligned(id, kStartupTimeout));
  const Eigen::Isometry3d before = *team->truth(id);
  team->drive(id, 0.2, 1.5);
  const Eigen::Isometry3d after = *team->truth(id);
  ASSERT_GT((after.translation() - before.translation()).norm(), 0.15) << "the robot did not move";
  const auto e = team->alignmentError(id);
  ASSERT_TRUE(e);
  EXPECT_LT(e->position, kMaxPositionError);
  EXPECT_LT(e->angle, kMaxAngleError);
}

TEST(AprilTagAligner, RealignDropsTheEstimateAndAlignsAgain) {
  const std::string id = team->aligned_robots.back();
  ASSERT_TRUE(team->waitAligned(id, kStartupTimeout));
  const size_t messages = team->alignedMessages(id);
  ros::ServiceClient client = team->nh().serviceClient<std_srvs::Trigger>("/" + id + "/april_tag_aligner/realign");
  ASSERT_TRUE(client.waitForExistence(ros::Duration(5.0)));
  std_srvs::Trigger call;
  const ros::WallTime start = ros::WallTime::now();
  ASSERT_TRUE(client.call(call));
  EXPECT_TRUE(call.response.success) << call.response.message;
  // `aligned` goes false, then true again once N new sightings agree.
  ASSERT_TRUE(waitFor([&] { return team->alignedMessages(id) >= messages + 2; }, 30.0))
      << "no false / true on " << id << "/aligned after ~realign";
  EXPECT_TRUE(team->aligned(id));
  std::printf("%s realigned in %.1f s\n", id.c_str(), (ros::WallTime::now() - start).toSec());
  ros::WallDuration(0.3).sleep();
  const auto e = team->alignmentError(id);
  ASSERT_TRUE(e);
  EXPECT_LT(e->position, kMaxPositionError);
  EXPECT_LT(e->angle, kMaxAngleError);
}

TEST(AprilTagAligner, ARobotThatDoesNotSeeTheTagPublishesNothingAndSaysWhy) {
  const std::string id = team->blind_robot;
  const std::string node = "/" + id + "/april_tag_aligner";
  auto from_blind = [&](const rosgraph_msgs::Log& m) {
    return m.name.find(id) != std::string::npos && m.level == rosgraph_msgs::Log::WARN &&
           m.msg.find("not in view") != std::string::npos;
  };
  ASSERT_TRUE(waitFor([&] { return team->rosout().count(from_blind) > 0; }, kStartupTimeout))
      << "no warning from " << node << " saying the tag is not in view";
  // Watch it a while: still nothing, and the warning throttled (the camera sends 3
  // images a second, each without the tag).
  const double watched_from = team->secondsSinceStart();
  ros::WallDuration(2.0 * team->log_period).sleep();
  const double watched = team->secondsSinceStart();
  EXPECT_FALSE(team->aligned(id));
  EXPECT_GE(team->alignedMessages(id), 1u) << "`aligned` is latched false from the start";
  EXPECT_FALSE(team->tf("world", id + "/odom")) << id << " has a world -> odom without seeing the tag";
  EXPECT_LE(team->rosout().count(from_blind), static_cast<size_t>(watched / team->log_period) + 1)
      << "over " << watched << " s (watched from " << watched_from << " s)";
  std::printf("%s: '%s'\n", id.c_str(), team->rosout().find(from_blind).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_april_tag_aligner_test");
  Team t;
  team = &t;
  return RUN_ALL_TESTS();
}
