// roam/AprilTagAligner's bad input (test/april_tag_aligner_inputs.test: the aligner alone
// in namespace robot4, tag 7 of 0.4 m, N = 2). Each bad message is logged naming the
// problem, counted on /diagnostics under its reason, and dropped, the node lives on, and
// good input afterwards still aligns:
//  - an image before any camera_info;
//  - an image in a depth encoding; an image of another size than camera_info; an
//    uncalibrated camera_info (K all zero);
//  - a good image of the tag (rendered by roam_sim's camera) with no tf odom -> camera;
//  - then, with that tf, two good images align the robot: world -> odom is the
//    transform the images were rendered with.
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <string>
#include <vector>

#include "rendered_tag_scene.h"
#include "ros_test_support.h"

namespace {

using roam::test::waitFor;

constexpr double kConnectTimeout = 20.0;  // [s]
constexpr double kLogTimeout = 5.0;       // [s]
constexpr double kLogPeriod = 0.5;        // [s] the aligner's ~log_period in the .test
const std::string kCameraFrame = "robot4/camera";

class AlignerInputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    spinner_.start();
    image_pub_ = nh_.advertise<sensor_msgs::Image>("/robot4/camera/rgb/image", 5);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("/robot4/camera/rgb/camera_info", 5, true);
    aligned_sub_ = nh_.subscribe<std_msgs::Bool>("/robot4/aligned", 5,
                                                 [this](const std_msgs::Bool::ConstPtr& m) { aligned_ = m->data; });
    ASSERT_TRUE(waitFor([&] { return image_pub_.getNumSubscribers() > 0 && info_pub_.getNumSubscribers() > 0; },
                        kConnectTimeout))
        << "the aligner did not subscribe its camera";
  }

  sensor_msgs::CameraInfo info(double fx) const {
    sensor_msgs::CameraInfo msg;
    msg.header.frame_id = kCameraFrame;
    msg.width = scene_.camera.width();
    msg.height = scene_.camera.height();
    msg.K = {fx, 0, scene_.camera.cx(), 0, fx, scene_.camera.cy(), 0, 0, 1};
    return msg;
  }

  /// The scene seen from world_T_camera, as the camera would publish it (rgb8).
  sensor_msgs::ImagePtr rendered(const Eigen::Isometry3d& world_T_camera) const {
    const roam::alignment::GreyImage grey = scene_.greyFrom(world_T_camera);
    sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
    msg->header.frame_id = kCameraFrame;
    msg->header.stamp = ros::Time::now();
    msg->width = grey.width;
    msg->height = grey.height;
    msg->encoding = "rgb8";
    msg->step = 3 * grey.width;
    for (const uint8_t g : grey.pixels) msg->data.insert(msg->data.end(), {g, g, g});
    return msg;
  }

  sensor_msgs::ImagePtr blank(const std::string& encoding, uint32_t width, uint32_t height, uint32_t bytes) const {
    sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
    msg->header.frame_id = kCameraFrame;
    msg->header.stamp = ros::Time::now();
    msg->width = width;
    msg->height = height;
    msg->encoding = encoding;
    msg->step = width * bytes;
    msg->data.assign(msg->step * height, 0);
    return msg;
  }

  /// Publishes `image` until the aligner logs a message (at least `level`) containing
  /// `text`: once a ~log_period, so the throttle lets it through, until kLogTimeout.
  /// The first message may come before /rosout reaches the test: hence the repetition.
  bool publishUntilLogged(const sensor_msgs::ImagePtr& image, uint8_t level, const std::string& text) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(kLogTimeout);
    auto matches = [&](const rosgraph_msgs::Log& m) {
      return m.level >= level && m.name.find("robot4") != std::string::npos && m.msg.find(text) != std::string::npos;
    };
    const size_t before = rosout_.count(matches);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      image->header.stamp = ros::Time::now();
      image_pub_.publish(image);
      if (waitFor([&] { return rosout_.count(matches) > before; }, kLogPeriod + 0.1)) return true;
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  roam::test::RosoutRecord rosout_{nh_};
  roam::test::DiagnosticsRecord diagnostics_{nh_};
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber aligned_sub_;
  std::atomic<bool> aligned_{false};
  const roam::alignment::test::TagScene scene_{};
};

TEST_F(AlignerInputsTest, BadInputIsLoggedAndDroppedAndGoodInputStillAligns) {
  // Robot4's odom frame, 0.5 m and 0.3 rad off the world, and its camera 1.5 m from the
  // tag, 20 deg to its side.
  Eigen::Isometry3d world_T_odom = Eigen::Isometry3d::Identity();
  world_T_odom.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world_T_odom.translation() = Eigen::Vector3d(0.5, -0.2, 0.0);
  const Eigen::Isometry3d world_T_camera = scene_.viewFrom(1.5, 20 * roam::alignment::test::kDeg);

  EXPECT_TRUE(publishUntilLogged(rendered(world_T_camera), rosgraph_msgs::Log::WARN, "no camera_info"))
      << "image before camera_info";

  info_pub_.publish(info(scene_.camera.fx()));
  ros::WallDuration(0.3).sleep();
  EXPECT_TRUE(publishUntilLogged(blank("32FC1", scene_.camera.width(), scene_.camera.height(), 4),
                                 rosgraph_msgs::Log::ERROR, "encoding '32FC1'"));
  EXPECT_TRUE(publishUntilLogged(blank("rgb8", 320, 240, 3), rosgraph_msgs::Log::ERROR, "image is 320x240"));

  info_pub_.publish(info(0.0));
  ros::WallDuration(0.3).sleep();
  EXPECT_TRUE(publishUntilLogged(rendered(world_T_camera), rosgraph_msgs::Log::ERROR, "uncalibrated"));

  info_pub_.publish(info(scene_.camera.fx()));
  ros::WallDuration(0.3).sleep();
  EXPECT_TRUE(publishUntilLogged(rendered(world_T_camera), rosgraph_msgs::Log::WARN, "no tf robot4/odom"))
      << "tag seen, camera frame unknown";
  EXPECT_FALSE(aligned_);
  // Each drop counted under its reason (InputDiagnostics writes numbers as '#').
  const std::string node = "roam/AprilTagAligner: robot4";
  const std::vector<std::vector<std::string>> counters = {{"dropped image: no camera_info yet"},
                                                          {"dropped image:", "encoding '#FC#'"},
                                                          {"dropped image:", "image is #x#"},
                                                          {"dropped image:", "uncalibrated"},
                                                          {"dropped image: tag seen, no tf at the image's stamp"}};
  for (const auto& counter : counters)
    EXPECT_TRUE(waitFor([&] { return diagnostics_.countWith(node, counter) > 0; }, 3.0))
        << "no counter with '" << counter.back() << "' in " << node << " on /diagnostics";

  // A 1 kHz flood of images of the wrong size for a second: counted, logged a few times
  // only (~log_period), and the aligner still aligns from the good images below.
  const std::vector<std::string> wrong_size = {"dropped image:", "image is #x#"};
  const uint64_t before = diagnostics_.countWith(node, wrong_size);
  const auto wrong_size_logged = [](const rosgraph_msgs::Log& m) {
    return m.name.find("robot4") != std::string::npos && m.msg.find("image is 320x240") != std::string::npos;
  };
  const size_t logged_before = rosout_.count(wrong_size_logged);
  const sensor_msgs::ImagePtr small = blank("rgb8", 320, 240, 3);
  ros::WallRate kHz(1000.0);
  for (int i = 0; i < 1000; ++i) {
    image_pub_.publish(small);
    kHz.sleep();
  }
  EXPECT_TRUE(waitFor([&] { return diagnostics_.countWith(node, wrong_size) > before + 100; }, 3.0))
      << "fewer than 100 of 1000 flooded images were counted";
  EXPECT_LE(rosout_.count(wrong_size_logged) - logged_before, 3u) << "the flood is not throttled in the log";
  EXPECT_FALSE(aligned_);

  // Now the camera's pose in odom, and N = 2 images: aligned at the true offset.
  tf2_ros::StaticTransformBroadcaster static_tf;
  geometry_msgs::TransformStamped odom_T_camera = tf2::eigenToTransform(world_T_odom.inverse() * world_T_camera);
  odom_T_camera.header.stamp = ros::Time(0);
  odom_T_camera.header.frame_id = "robot4/odom";
  odom_T_camera.child_frame_id = kCameraFrame;
  static_tf.sendTransform(odom_T_camera);
  ros::WallDuration(0.5).sleep();
  for (int i = 0; i < 2 && !aligned_; ++i) {
    image_pub_.publish(rendered(world_T_camera));
    waitFor([&] { return aligned_.load(); }, 1.0);
  }
  ASSERT_TRUE(waitFor([&] { return aligned_.load(); }, kLogTimeout)) << "good images after bad ones did not align";

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer, nh_);
  ASSERT_TRUE(waitFor([&] { return buffer.canTransform("world", "robot4/odom", ros::Time(0)); }, kLogTimeout));
  const Eigen::Isometry3d estimate =
      tf2::transformToEigen(buffer.lookupTransform("world", "robot4/odom", ros::Time(0)));
  EXPECT_LT((estimate.translation() - world_T_odom.translation()).norm(), 0.05);
  EXPECT_LT(roam::alignment::test::angleBetween(estimate, world_T_odom), 2 * roam::alignment::test::kDeg);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_april_tag_aligner_inputs_test");
  return RUN_ALL_TESTS();
}
