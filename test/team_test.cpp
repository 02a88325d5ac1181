// A simulated team end to end (test/team.test): three robots with roam/Consensus (full
// topology, collaborative) and one robot exploring alone in the same office at the same
// time. After ~coverage_time seconds every robot's team map (team_octomap) must cover
// more of the office's ground than the lone robot's map then; and each robot's map
// discrepancy phi (consensus_stats phi_map, 6.2), averaged over 15 s, must be lower at
// the end of ~budget seconds than around half of it. The coverage is compared before
// the end because in the small office every robot that gets through the doors ends
// near the same ~0.97 of observable ground: how fast it gets there is what a team changes.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/SemanticOctomap.h>
#include <ros/ros.h>

#include <cmath>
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

  /// A value of the robot's newest consensus_stats, -1 before the first.
  double stat(const std::string& id, const std::string& key) {
    TeamRobot& r = robots_[id];
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.stats.find(key);
    return it == r.stats.end() ? -1.0 : std::stod(it->second);
  }
  double phi(const std::string& id) { return stat(id, "phi_map"); }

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

  /// One progress line: solo's and every team map's ground coverage, and phi.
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
  double budget = 180.0, coverage_time = 60.0;
  ros::NodeHandle("~").getParam("budget", budget);
  ros::NodeHandle("~").getParam("coverage_time", coverage_time);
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

  // phi changes at every integration (t_m^int = 5 s) with the evidence each robot just
  // gathered: compare its mean over the window around half the budget with the mean over
  // the last window.
  const double window = 15.0;
  const ros::WallTime start = ros::WallTime::now();
  auto elapsed = [&] { return (ros::WallTime::now() - start).toSec(); };
  std::map<std::string, double> phi_mid, phi_end, coverage;
  double solo = -1.0;
  int mid_samples = 0, end_samples = 0;
  while (ros::ok() && elapsed() < budget) {
    ros::WallDuration(5.0).sleep();
    const double t = elapsed();
    report(t, office);
    if (solo < 0.0 && t >= coverage_time) {
      solo = soloCoverage(office);
      for (const std::string& id : kTeam) coverage[id] = teamCoverage(id, office);
    }
    const bool mid = std::fabs(t - budget / 2) <= window / 2, end = t >= budget - window;
    mid_samples += mid;
    end_samples += end;
    for (const std::string& id : kTeam) {
      if (mid) phi_mid[id] += phi(id);
      if (end) phi_end[id] += phi(id);
    }
  }
  ASSERT_GT(mid_samples, 0);
  ASSERT_GT(end_samples, 0);
  ASSERT_GE(solo, 0.0);
  for (const std::string& id : kTeam) {
    EXPECT_GT(coverage[id], solo) << id << "'s team map against the lone robot's map after " << coverage_time << " s";
    std::printf("%s: phi %.3g around half-way, %.3g at the end; %.0f B/s sent\n", id.c_str(),
                phi_mid[id] / mid_samples, phi_end[id] / end_samples, stat(id, "bytes_sent_per_s"));
    EXPECT_LT(phi_end[id] / end_samples, phi_mid[id] / mid_samples) << id << ": phi at the end against half-way";
    EXPECT_GT(phi_mid[id], 0.0) << id;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_team_test");
  return RUN_ALL_TESTS();
}
