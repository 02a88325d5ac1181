// Single-robot exploration end to end (test/explore.test): roam/SimRobot in a 12 m
// office, the mapping nodelets, roam/SsmiPlanner (objective ssmi) and roam/PathFollower.
// Every 10 s the test fetches the map (semantic_mapping/get_map) and scores it against
// the simulator's own world (roam::sim::evaluateMap, the same world built from the
// simulator's parameters). It passes when the ground coverage reaches ~target_ground_coverage
// within ~budget seconds with at most ~max_collision_reports collision reports of the
// simulator, and checks that the planner published paths and scored frontiers.
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <roam/FollowerStatus.h>
#include <roam/GetSemanticOctomap.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <string>

#include "office_coverage.h"
#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace {

const std::string kNs = "/robot1";

class Exploration : public ::testing::Test {
 protected:
  Exploration() : log_(nh_) {}

  /// The robot's map now, scored against the world.
  bool evaluate(const roam::sim::VoxelWorld& world, const roam::SemanticOcTreeOptions& map_options,
                roam::sim::MapMetrics& metrics) {
    roam::GetSemanticOctomap srv;
    if (!ros::service::call(kNs + "/semantic_mapping/get_map", srv)) return false;
    roam::SemanticOcTree tree(map_options);
    roam::MapCodec::apply(roam::MapCodec::decode(srv.response.map.data), tree);
    metrics = roam::test::officeMetrics(tree, world);
    return true;
  }

  ros::NodeHandle nh_;
  roam::test::RosoutRecord log_;
};

TEST_F(Exploration, CoversTheOfficeWithoutCollisions) {
  ros::NodeHandle pnh("~");
  double budget = 300.0, target = 0.8;
  int max_collisions = 0;
  pnh.getParam("budget", budget);
  pnh.getParam("target_ground_coverage", target);
  pnh.getParam("max_collision_reports", max_collisions);

  std::atomic<int> paths{0}, frontier_msgs{0};
  std::atomic<double> travelled{0.0};
  ros::Subscriber path_sub = nh_.subscribe<nav_msgs::Path>(
      kNs + "/planned_path", 10, [&](const nav_msgs::Path::ConstPtr& p) { paths += !p->poses.empty(); });
  ros::Subscriber frontier_sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      kNs + "/frontiers", 10, [&](const visualization_msgs::MarkerArray::ConstPtr&) { ++frontier_msgs; });
  ros::Subscriber status_sub = nh_.subscribe<roam::FollowerStatus>(
      kNs + "/follower_status", 10, [&](const roam::FollowerStatus::ConstPtr& s) { travelled = s->travelled_m; });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  ASSERT_TRUE(ros::service::waitForService(kNs + "/semantic_mapping/get_map", ros::Duration(60.0)));
  const roam::sim::VoxelWorld office = roam::test::simulatedWorld(kNs + "/sim_robot");
  const roam::SemanticOcTreeOptions map_options = roam::mapOptionsFromRos(ros::NodeHandle(kNs + "/semantic_mapping"));

  roam::sim::MapMetrics metrics;
  const ros::WallTime start = ros::WallTime::now();
  double elapsed = 0.0;
  while (ros::ok() && (elapsed = (ros::WallTime::now() - start).toSec()) < budget) {
    ros::WallDuration(10.0).sleep();
    ASSERT_TRUE(evaluate(office, map_options, metrics));
    std::printf("t = %5.0f s  ground coverage %.3f  volume coverage %.3f  normalised entropy %.3f  driven %.1f m  "
                "paths %d\n",
                (ros::WallTime::now() - start).toSec(), metrics.ground_coverage, metrics.volume_coverage,
                metrics.normalised_entropy, travelled.load(), paths.load());
    std::fflush(stdout);
    if (metrics.ground_coverage >= target) break;
  }
  EXPECT_GE(metrics.ground_coverage, target) << "after " << elapsed << " s";
  EXPECT_GT(paths, 1) << "the planner published no paths to frontiers";
  EXPECT_GT(frontier_msgs, 0);
  EXPECT_GT(travelled, 5.0);
  // The simulator reports a base pushing against a solid every 2 s (explore.test allows
  // none: the "no collision").
  const size_t collisions = log_.count(
      [](const rosgraph_msgs::Log& m) { return m.msg.find("collided with the world") != std::string::npos; });
  EXPECT_LE(collisions, static_cast<size_t>(max_collisions)) << "collision reports of the simulator";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_explore_test");
  return RUN_ALL_TESTS();
}
