// A simulated team end to end (test/team.test): three robots with roam/Consensus (full
// topology, collaborative) and one robot exploring alone in the same office at the same
// time. After ~budget seconds every robot's team map (team_octomap) must cover more of
// the office's ground than the lone robot's map, and each robot's map discrepancy phi
// (consensus_stats phi_map, 6.2) must be below its value at half the budget.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/SemanticOctomap.h>
#include <ros/ros.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "office_coverage.h"
#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace {

const std::vector<std::string> kTeam = {"robot1", "robot2", "robot3"};

/// The newest team map and consensus statistics of one robot.
struct TeamRobot {
  std::mutex mutex;
  roam::SemanticOctomapConstPtr map;
  std::map<std::string, std::string> stats;
};

class Team : public ::testing::Test {
 protected:
  Team() : spinner_(2) {
    for (const std::string& id : kTeam) {
      TeamRobot& r = robots_[id];
      subs_.push_back(nh_.subscribe<roam::SemanticOctomap>(
          "/" + id + "/team_octomap", 1, [&r](const roam::SemanticOctomapConstPtr& m) {
            std::lock_guard<std::mutex> lock(r.mutex);
            r.map = m;
          }));
      subs_.push_back(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
          "/" + id + "/consensus_stats", 1, [&r](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(r.mutex);
            r.stats.clear();
            for (const auto& kv : m->status.at(0).values) r.stats[kv.key] = kv.value;
          }));
    }
    spinner_.start();
  }

  double phi(const std::string& id) {
    TeamRobot& r = robots_[id];
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.stats.find("phi_map");
    return it == r.stats.end() ? -1.0 : std::stod(it->second);
  }

  double teamCoverage(const std::string& id, const roam::sim::VoxelWorld& world) {
    roam::SemanticOctomapConstPtr msg;
    {
      TeamRobot& r = robots_[id];
      std::lock_guard<std::mutex> lock(r.mutex);
      msg = r.map;
    }
    if (!msg) return 0.0;
    roam::SemanticOcTree tree(map_options_);
    roam::MapCodec::apply(roam::MapCodec::decode(msg->data), tree);
    return roam::test::officeMetrics(tree, world).ground_coverage;
  }

  double soloCoverage(const roam::sim::VoxelWorld& world) {
    roam::GetSemanticOctomap srv;
    if (!ros::service::call("/solo/semantic_mapping/get_map", srv)) return 0.0;
    roam::SemanticOcTree tree(map_options_);
    roam::MapCodec::apply(roam::MapCodec::decode(srv.response.map.data), tree);
    return roam::test::officeMetrics(tree, world).ground_coverage;
  }

  void report(double t, const roam::sim::VoxelWorld& world) {
    std::printf("t = %5.0f s  solo %.3f", t, soloCoverage(world));
    for (const std::string& id : kTeam) std::printf("  %s %.3f phi %.3g", id.c_str(), teamCoverage(id, world), phi(id));
    std::printf("\n");
    std::fflush(stdout);
  }

  ros::NodeHandle nh_;
  roam::SemanticOcTreeOptions map_options_;
  std::map<std::string, TeamRobot> robots_;
  std::vector<ros::Subscriber> subs_;
  ros::AsyncSpinner spinner_;
};

TEST_F(Team, CoversMoreThanOneRobotAndAgreesMoreAtTheEnd) {
  double budget = 90.0;
  ros::NodeHandle("~").getParam("budget", budget);
  ASSERT_TRUE(ros::service::waitForService("/solo/semantic_mapping/get_map", ros::Duration(120.0)));
  map_options_ = roam::mapOptionsFromRos(ros::NodeHandle("/robot1/semantic_mapping"));
  const roam::sim::VoxelWorld office = roam::test::simulatedWorld("/robot1/sim_robot");
  ASSERT_TRUE(roam::test::waitFor(
      [&] {
        for (const std::string& id : kTeam)
          if (phi(id) < 0.0) return false;
        return true;
      },
      60.0))
      << "not every consensus node publishes its statistics";

  const ros::WallTime start = ros::WallTime::now();
  auto elapsed = [&] { return (ros::WallTime::now() - start).toSec(); };
  std::map<std::string, double> phi_mid;
  while (ros::ok() && elapsed() < budget) {
    ros::WallDuration(5.0).sleep();
    report(elapsed(), office);
    if (phi_mid.empty() && elapsed() >= budget / 2)
      for (const std::string& id : kTeam) phi_mid[id] = phi(id);
  }
  const double solo = soloCoverage(office);
  for (const std::string& id : kTeam) {
    EXPECT_GT(teamCoverage(id, office), solo) << id << "'s team map against the lone robot's map";
    EXPECT_LT(phi(id), phi_mid[id]) << id << ": phi at the end against half-way";
    EXPECT_GT(phi_mid[id], 0.0) << id;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_team_test");
  return RUN_ALL_TESTS();
}
