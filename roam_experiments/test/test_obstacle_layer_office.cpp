// The follower's obstacle layer (ssmi_planner's RecentObstacles) on what roam/SimRobot's
// camera sees in the office, with its range noise (0.1 m along each ray), from the
// camera mounts the launch files use: the floor around the robot does not become
// obstacles, not even under a robot standing still (a team's start), and the edge of a
// table top the 0.2 m map loses does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "roam_experiments/simulated_sensor.h"
#include "roam_experiments/world_clearance.h"
#include "roam_sim/office_world.h"
#include "roam_sim/sim_classes.h"
#include "ssmi_planner/recent_obstacles.h"

namespace roam {
namespace experiments {
namespace {

/// A camera of 160 x 120 pixels, 87 degrees, `ahead` m ahead of the base and `up` m up,
/// pitched `down` rad.
struct CameraMount {
  std::string name;
  double ahead, up, down;
};

/// explore.launch's roam/SimRobot and config/jackal.yaml's (robot.launch; scripts/team
/// --multimaster runs it with the simulator as its drivers), then config/husky.yaml's.
const CameraMount kSim{"sim", 0.2, 0.5, 0.1}, kJackal{"jackal", 0.18, 0.3, 0.1}, kHusky{"husky", 0.35, 0.65, 0.15};

SimulatedSensorOptions cameraOn(const CameraMount& mount) {
  SimulatedSensorOptions o;
  o.camera = sim::CameraModel::fromHorizontalFov(160, 120, 87.0 * M_PI / 180.0);
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(mount.ahead, 0.0, mount.up);
  body.linear() = Eigen::AngleAxisd(mount.down, Eigen::Vector3d::UnitY()).toRotationMatrix();
  o.base_T_camera = body * sim::cameraBodyToOptical();
  return o;
}

/// The layer after `scans` frames from `pose`, 0.1 s apart, surfaces only (as
/// surfacePointsFromPointCloud2 reads roam/SemanticCloud's cloud).
RecentObstacles layerFrom(const sim::World& world, const CameraMount& mount, const PlanarPose& pose, int scans,
                          uint64_t seed) {
  const SimulatedSensorOptions sensor = cameraOn(mount);
  RecentObstacles layer;
  for (int k = 0; k < scans; ++k) {
    const Scan s = simulateScan(world, sensor, pose, seed * 1000 + k);
    std::vector<Eigen::Vector3d> points;
    for (size_t i = 0; i < s.cloud.size(); ++i)
      if (s.cloud.labels[i] != kFreeClassId)
        points.emplace_back(s.cloud.points[i].x(), s.cloud.points[i].y(), s.cloud.points[i].z());
    layer.insert(points, s.origin, 0.0, 0.1 * k);
  }
  return layer;
}

sim::VoxelWorld office() {
  sim::OfficeOptions o;
  o.door_width = 2.0;  // scripts/explore's and scripts/team's office
  return sim::makeOffice(0, 12.0, o);
}

/// The cells' distances to the nearest solid of the band, sorted, printed.
std::vector<double> sortedDistances(std::vector<double> distances, const std::string& what) {
  std::sort(distances.begin(), distances.end());
  if (!distances.empty())
    std::printf("%s: %zu cells; distance to the nearest solid: median %.3f, 99 %% %.3f, max %.3f m\n", what.c_str(),
                distances.size(), distances[distances.size() / 2], distances[distances.size() * 99 / 100],
                distances.back());
  return distances;
}

// 20 random poses at least 1 m from anything, 10 frames each: every cell lies within the
// range noise's smear (0.1 m along each ray) of a solid of the band. With min_z 0.15 m
// cells up to 1.9 m from any solid came up (floor points that the noise pulled towards
// the camera, below its lowest rays). Not so on the Husky's mount: its band begins 0.4 m
// below the lens, and the simulator's noise, ten times a real camera's at 1 m, puts
// some cells 1.3 m off any solid (config/husky.yaml, README).
TEST(ObstacleLayerInTheOffice, NoCellFarFromASolidOfTheBaseBand) {
  const sim::VoxelWorld world = office();
  const WorldClearance clearance(world, ClearanceOptions());
  for (const CameraMount& mount : {kSim, kJackal}) {
    SCOPED_TRACE(mount.name);
    std::vector<double> distances;
    for (const PlanarPose& pose : clearance.randomFreePoses(20, 1.0, 3)) {
      const RecentObstacles layer = layerFrom(world, mount, pose, 10, static_cast<uint64_t>(pose.x * 1000));
      for (const Eigen::Vector2d& c : layer.obstacles()) distances.push_back(clearance.at(c));
    }
    distances = sortedDistances(distances, mount.name);
    ASSERT_GT(distances.size(), 1000u);
    EXPECT_LE(distances[distances.size() / 2], 0.1);
    EXPECT_LE(distances.back(), 0.4);
  }
}

// A robot standing at a team's start (the crossing of the office, 1.2 m from the nearest
// wall) while the first plan is made: 200 frames (20 s, the layer's lifetime) from one
// pose. Its noise-lifted floor points fall into the same few cells just before the
// camera frame after frame; before ~vote_window and ~min_range two of them made a cell
// an obstacle, 1.56 m from any solid before the Jackal (0.05 m ahead of its lens) and
// 1.28 m before the Husky, and robot1 of team_multimaster_test stood blocked at the
// team's start for 30 s.
TEST(ObstacleLayerInTheOffice, NoCellAppearsBeforeARobotStandingStill) {
  const sim::VoxelWorld world = office();
  const WorldClearance clearance(world, ClearanceOptions());
  for (const CameraMount& mount : {kSim, kJackal, kHusky}) {
    SCOPED_TRACE(mount.name);
    for (const PlanarPose& start : {PlanarPose{0.0, 0.0, 0.0}, PlanarPose{0.0, 0.0, 1.5708}}) {
      const RecentObstacles layer = layerFrom(world, mount, start, 200, 7);
      std::vector<double> distances;
      for (const Eigen::Vector2d& c : layer.obstacles()) distances.push_back(clearance.at(c));
      distances = sortedDistances(distances, mount.name + " standing");
      EXPECT_TRUE(distances.empty() || distances.back() <= 0.4) << distances.back();
    }
  }
}

// The table a robot of scripts/team stalled against (its top's corner at (4.66, 3.69),
// 0.70-0.75 m up, the legs 4-10 cm inside): seen from 1 m, the top's edge is in the layer.
TEST(ObstacleLayerInTheOffice, TheEdgeOfATableTopIsAnObstacle) {
  const sim::VoxelWorld world = office();
  const PlanarPose facing_the_corner{5.2, 2.9, 2.17};
  const RecentObstacles layer = layerFrom(world, kSim, facing_the_corner, 10, 1);
  int on_the_top = 0;
  for (const Eigen::Vector2d& c : layer.obstacles()) {
    bool top = false;
    for (double dx = -0.1; dx <= 0.1 && !top; dx += 0.05)
      for (double dy = -0.1; dy <= 0.1 && !top; dy += 0.05)
        top = world.classAt(Eigen::Vector3d(c.x() + dx, c.y() + dy, 0.725)) == sim::office::kTable &&
              world.classAt(Eigen::Vector3d(c.x() + dx, c.y() + dy, 0.4)) == 0;  // the top, not a leg
    on_the_top += top;
  }
  EXPECT_GE(on_the_top, 5) << layer.size() << " cells";
}

}  // namespace
}  // namespace experiments
}  // namespace roam
