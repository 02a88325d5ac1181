// A simulated team end to end (test/team.test): three robots with roam/Consensus (full
// topology, collaborative) and one robot exploring alone in the same office at the same
// time. Around ~coverage_time seconds (the mean over ~coverage_window) every robot's
// team map (team_octomap) must cover more of the office's ground than the lone robot's
// map then. For the last ~phi_window seconds of ~budget the test pauses the team
// robots' followers (path_follower/pause): the mission's end, the bases standing, their
// cameras still mapping. Each robot's map discrepancy phi (consensus_stats phi_map, 6.2,
// on the clamped team maps) must then be below what it was while the team explored
// (from when the team maps' mean coverage reached ~explore_coverage_from until it
// reached ~explore_coverage_to), as the median of the values of the integrations in
// each window. Robots that drive on to the end keep adding a round's new evidence to
// every phi (a robot's own, not yet shared), along unseen walls as much as while
// exploring: a clean-clone CI run failed on 55.2e3 at the end against 43.5e3 with them
// driving. The coverage is compared while the team
// explores, over a window of a minute, because every robot that gets through the doors
// ends near the same ~0.99 of observable ground: how fast it gets there is what a team
// changes. In the 20 m office the team maps reached 0.96 by 93 s and solo 0.65 by
// 111 s (one run); in the 12 m office a fast solo was at 0.93 by 51 s, level with a team
// whose first rounds (Alg. 7's k_p iterations before anyone drives) had been slow.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/SemanticOctomap.h>
#include <rosgraph_msgs/Log.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "office_coverage.h"
#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace {

const std::vector<std::string> kTeam = {"robot1", "robot2", "robot3"};

/// phi_map of one integration, at the wall time the test first saw it.
struct PhiSample {
  ros::WallTime at;
  double phi;
};

/// The newest team map and consensus statistics of one robot, and phi_map of each of its
/// integrations.
struct TeamRobot {
  std::mutex mutex;
  roam::SemanticOctomapConstPtr map;
  std::map<std::string, std::string> stats;
  std::vector<PhiSample> phi_per_integration;
};

/// The median phi of the samples in [from, to); -1 without any.
double medianPhi(const std::vector<PhiSample>& samples, const ros::WallTime& from, const ros::WallTime& to) {
  std::vector<double> phi;
  for (const PhiSample& s : samples)
    if (s.at >= from && s.at < to) phi.push_back(s.phi);
  if (phi.empty()) return -1.0;
  std::sort(phi.begin(), phi.end());
  const size_t n = phi.size();
  return n % 2 ? phi[n / 2] : 0.5 * (phi[n / 2 - 1] + phi[n / 2]);
}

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
            const std::string integrations = r.stats["map_integrations"];
            r.stats.clear();
            for (const auto& kv : m->status.at(0).values) r.stats[kv.key] = kv.value;
            // The statistics come every second, phi changes at each integration (t_m^pub).
            if (r.stats.count("phi_map") && r.stats["map_integrations"] != integrations)
              r.phi_per_integration.push_back({ros::WallTime::now(), std::stod(r.stats["phi_map"])});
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

  /// Solo's and every team map's ground coverage now, printed as one progress line with phi.
  std::map<std::string, double> report(double t, const roam::sim::VoxelWorld& world) {
    std::map<std::string, double> coverage{{"solo", soloCoverage(world)}};
    std::printf("t = %5.0f s  solo %.3f", t, coverage["solo"]);
    for (const std::string& id : kTeam) {
      coverage[id] = teamCoverage(id, world);
      std::printf("  %s %.3f phi %.3g", id.c_str(), coverage[id], phi(id));
    }
    std::printf("\n");
    std::fflush(stdout);
    return coverage;
  }

  ros::NodeHandle nh_;
  roam::test::RosoutRecord rosout_{nh_};
  roam::SemanticOcTreeOptions map_options_;
  std::map<std::string, TeamRobot> robots_;
  std::vector<ros::Subscriber> subs_;
  ros::AsyncSpinner spinner_;
};

TEST_F(Team, CoversMoreThanOneRobotAndAgreesMoreAtTheEnd) {
  double budget = 180.0, coverage_time = 50.0;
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

  // phi changes at every integration with the evidence each robot gathered in the round
  // before: single rounds differ by 10x as the robots turn towards new ground or drive
  // through known rooms, so each window holds several rounds and its median counts. The
  // first window is the exploration, not a fixed time: a team that covers the office in
  // 70 s would have both windows after it, where phi only creeps down.
  double window = 60.0, explore_from = 0.5, explore_to = 0.9;
  ros::NodeHandle("~").getParam("phi_window", window);
  ros::NodeHandle("~").getParam("explore_coverage_from", explore_from);
  ros::NodeHandle("~").getParam("explore_coverage_to", explore_to);
  std::optional<ros::WallTime> exploring_from, exploring_to;
  const ros::WallTime start = ros::WallTime::now();
  const ros::Time log_origin = ros::Time::now();
  auto elapsed = [&] { return (ros::WallTime::now() - start).toSec(); };
  // Coverage as the mean of the samples within coverage_window / 2 of coverage_time: a
  // team map is published at each integration, so a single sample lags by up to a round.
  double coverage_window = 60.0;
  ros::NodeHandle("~").getParam("coverage_window", coverage_window);
  std::map<std::string, double> coverage_sum;
  int coverage_samples = 0;
  // Every sample as "t: solo robot1 robot2 robot3", for the failure messages (CI shows those).
  std::string coverage_trace;
  std::optional<ros::WallTime> paused_at;
  while (ros::ok() && elapsed() < budget) {
    ros::WallDuration(5.0).sleep();
    if (!paused_at && elapsed() >= budget - window) {
      for (const std::string& id : kTeam) {
        std_srvs::SetBool pause;
        pause.request.data = true;
        ASSERT_TRUE(ros::service::call("/" + id + "/path_follower/pause", pause) && pause.response.success)
            << id << "'s follower did not pause";
      }
      paused_at = ros::WallTime::now();
      std::printf("t = %5.0f s  the team robots' followers paused\n", elapsed());
    }
    const double t = elapsed();
    const std::map<std::string, double> now = report(t, office);
    char sample[96];
    std::snprintf(sample, sizeof sample, "\n  %3.0f s: %.3f %.3f %.3f %.3f", t, now.at("solo"), now.at(kTeam[0]),
                  now.at(kTeam[1]), now.at(kTeam[2]));
    coverage_trace += sample;
    if (std::fabs(t - coverage_time) <= coverage_window / 2) {
      ++coverage_samples;
      for (const auto& [id, c] : now) coverage_sum[id] += c;
    }
    double team_coverage = 0.0;
    for (const std::string& id : kTeam) team_coverage += now.at(id) / kTeam.size();
    // A team map is up to a round old when sampled: the window opens a round earlier.
    if (!exploring_from && team_coverage >= explore_from)
      exploring_from = ros::WallTime::now() - ros::WallDuration(5.0);
    if (!exploring_to && team_coverage >= explore_to) exploring_to = ros::WallTime::now();
  }
  ASSERT_GT(coverage_samples, 0);
  ASSERT_TRUE(exploring_from) << "the team maps never covered " << explore_from
                              << " of the ground; ground coverage of solo and robot1-3 over time:" << coverage_trace;
  ASSERT_TRUE(paused_at);
  if (!exploring_to || *exploring_to > *paused_at) {
    // The team was still exploring when the followers paused (in one CI run its maps
    // stood at 0.82 from 84 s on while the robots drove their rows): the exploration
    // window ends there.
    std::printf("the team maps did not cover %.2f of the ground before the pause: phi while exploring is taken "
                "up to the pause\n",
                explore_to);
    exploring_to = *paused_at;
  }
  const double solo = coverage_sum["solo"] / coverage_samples;
  const ros::WallTime end_from = *paused_at, end_to = ros::WallTime::now();
  const double from = coverage_time - coverage_window / 2, to = coverage_time + coverage_window / 2;
  // What the team's nodes said up to the window's end, for a team slower than solo (a
  // clean-clone CI run of 2026-12-23 stood at 0.58-0.66 from 62 to 95 s): warnings and
  // the rounds' outcomes (rostest keeps no node logs).
  const std::string team_log = rosout_.summary(
      [](const rosgraph_msgs::Log& m) {
        return m.name.rfind("/robot", 0) == 0 &&
               (m.level >= rosgraph_msgs::Log::WARN || m.msg.find(" done: ") != std::string::npos);
      },
      log_origin, 0.0, to, 120);
  for (const std::string& id : kTeam) {
    const double team = coverage_sum[id] / coverage_samples;
    std::printf("%s: coverage %.3f against solo's %.3f from %.0f to %.0f s\n", id.c_str(), team, solo, from, to);
    EXPECT_GT(team, solo) << id << "'s team map against the lone robot's map from " << from << " to " << to
                          << " s; ground coverage of solo and robot1-3 over time:" << coverage_trace
                          << "\nthe team's warnings and rounds until " << to << " s:\n" << team_log;
    TeamRobot& r = robots_[id];
    std::lock_guard<std::mutex> lock(r.mutex);
    const double exploring = medianPhi(r.phi_per_integration, *exploring_from, *exploring_to),
                 end = medianPhi(r.phi_per_integration, end_from, end_to);
    std::printf("%s: median phi %.3g while exploring (%.0f-%.0f s), %.3g at the end; %s B/s sent; phi per integration:",
                id.c_str(), exploring, (*exploring_from - start).toSec(), (*exploring_to - start).toSec(), end,
                r.stats["bytes_sent_per_s"].c_str());
    for (const PhiSample& p : r.phi_per_integration) std::printf(" %.0f:%.3g", (p.at - start).toSec(), p.phi);
    std::printf("\n");
    EXPECT_GT(exploring, 0.0) << id << ": no integration with a neighbour while the team explored";
    EXPECT_GE(end, 0.0) << id << ": no integration at the end";
    EXPECT_LT(end, exploring) << id << ": phi with the robots standing at the end against phi while the team explored";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "roam_team_test");
  return RUN_ALL_TESTS();
}
