// launch/robot.launch of one Jackal with roam/SimRobot as its drivers (test/robot_launch.test):
// the stack comes up. The robot aligns to the tag (robot1/aligned), roam/Consensus then
// reports itself aligned in consensus_stats, the mapper fills its map (its clouds need
// the aligner's world -> odom), every value of config/jackal.yaml reached the robot's
// namespace over explore.launch's defaults, and tf holds the platform's camera mount
// where the simulated camera sits.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <roam/MapStats.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <atomic>
#include <mutex>
#include <string>

#include "roam_sim/camera_model.h"
#include "ros_test_support.h"

namespace {

const std::string kNs = "/robot1";

/// Every leaf of the parameter tree `expected` holds the same value at `path` under kNs.
void expectSameParams(const std::string& path, XmlRpc::XmlRpcValue& expected) {
  if (expected.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto& [key, value] : expected) expectSameParams(path + "/" + key, value);
    return;
  }
  XmlRpc::XmlRpcValue actual;
  ASSERT_TRUE(ros::param::get(kNs + path, actual)) << kNs + path << " is not set";
  EXPECT_EQ(actual.toXml(), expected.toXml()) << kNs + path;
}

double param(const std::string& name) {
  double value = 0.0;
  EXPECT_TRUE(ros::param::get(name, value)) << name;
  return value;
}

TEST(RobotLaunch, ComesUpAlignedWithThePlatformsParameters) {
  ros::NodeHandle nh;
  std::atomic<bool> aligned{false};
  std::atomic<uint32_t> leaves{0};
  std::mutex mutex;
  std::string consensus_aligned;
  ros::Subscriber aligned_sub =
      nh.subscribe<std_msgs::Bool>(kNs + "/aligned", 1, [&](const std_msgs::Bool::ConstPtr& m) { aligned = m->data; });
  ros::Subscriber stats_sub = nh.subscribe<roam::MapStats>(
      kNs + "/map_stats", 5, [&](const roam::MapStats::ConstPtr& m) { leaves = m->leaves; });
  ros::Subscriber consensus_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      kNs + "/consensus_stats", 5, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& kv : m->status.at(0).values)
          if (kv.key == "aligned") consensus_aligned = kv.value;
      });
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer, nh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  auto consensusAligned = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return consensus_aligned;
  };

  EXPECT_TRUE(roam::test::waitFor([&] { return !consensusAligned().empty(); }, 40.0)) << "no consensus_stats";
  ASSERT_TRUE(roam::test::waitFor([&] { return aligned.load(); }, 40.0)) << "robot1/aligned never true";
  EXPECT_TRUE(roam::test::waitFor([&] { return consensusAligned() == "true"; }, 10.0));
  EXPECT_TRUE(roam::test::waitFor([&] { return leaves > 0; }, 20.0)) << "the map stays empty";

  XmlRpc::XmlRpcValue platform;
  ASSERT_TRUE(ros::param::get("~platform", platform));
  expectSameParams("", platform);
  bool waits = false;
  EXPECT_TRUE(ros::param::get(kNs + "/consensus/wait_for_alignment", waits));
  EXPECT_TRUE(waits);

  // The mount robot.launch publishes is where the simulator renders the camera from:
  // camera_x ahead, camera_z up, the optical frame (z forward, x right) tilted down.
  geometry_msgs::TransformStamped mount;
  ASSERT_NO_THROW(mount = tf_buffer.lookupTransform(kNs.substr(1) + "/base_link", kNs.substr(1) + "/camera",
                                                    ros::Time(0), ros::Duration(5.0)));
  const Eigen::Isometry3d base_T_camera = tf2::transformToEigen(mount);
  const std::string sim = kNs + "/sim_robot/";
  EXPECT_LT((base_T_camera.translation() - Eigen::Vector3d(param(sim + "camera_x"), 0.0, param(sim + "camera_z"))).norm(),
            1e-6);
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(param(sim + "camera_pitch"), Eigen::Vector3d::UnitY()).toRotationMatrix() *
      roam::sim::cameraBodyToOptical().linear();
  EXPECT_LT(Eigen::AngleAxisd(expected.transpose() * base_T_camera.linear()).angle(), 1e-5);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_robot_launch_test");
  return RUN_ALL_TESTS();
}
