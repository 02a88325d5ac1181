// The follower's obstacle layer (ssmi_planner's RecentObstacles) on what roam/SimRobot's
// camera sees in the office, with its range noise (0.1 m along each ray): the floor
// around the robot does not become obstacles, and the edge of a table top the 0.2 m
// map loses does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "roam_experiments/simulated_sensor.h"
#include "roam_experiments/world_clearance.h"
#include "roam_sim/office_world.h"
#include "roam_sim/sim_classes.h"
#include "ssmi_planner/recent_obstacles.h"

namespace roam {
namespace experiments {
namespace {

/// roam/SimRobot's camera: 160 x 120, 87 degrees, 0.2 m ahead, 0.5 m up, 0.1 rad down.
SimulatedSensorOptions simRobotCamera() {
  SimulatedSensorOptions o;
  o.camera = sim::CameraModel::fromHorizontalFov(160, 120, 87.0 * M_PI / 180.0);
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(0.2, 0.0, 0.5);
  body.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  o.base_T_camera = body * sim::cameraBodyToOptical();
  return o;
}

/// The layer after `scans` frames from `pose`, 0.1 s apart, surfaces only (as
/// surfacePointsFromPointCloud2 reads roam/SemanticCloud's cloud).
RecentObstacles layerFrom(const sim::World& world, const PlanarPose& pose, int scans, uint64_t seed) {
  const SimulatedSensorOptions sensor = simRobotCamera();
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

// 20 random poses at least 1 m from anything, 10 frames each: every cell lies within the
// range noise's smear (0.1 m along each ray) of a solid of the band. With min_z 0.15 m
// cells up to 1.9 m from any solid came up (floor points that the noise pulled towards
// the camera, below its lowest rays).
TEST(ObstacleLayerInTheOffice, NoCellFarFromASolidOfTheBaseBand) {
  const sim::VoxelWorld world = office();
  const WorldClearance clearance(world, ClearanceOptions());
  std::vector<double> distances;
  for (const PlanarPose& pose : clearance.randomFreePoses(20, 1.0, 3)) {
    const RecentObstacles layer = layerFrom(world, pose, 10, static_cast<uint64_t>(pose.x * 1000));
    for (const Eigen::Vector2d& c : layer.obstacles()) distances.push_back(clearance.at(c));
  }
  ASSERT_GT(distances.size(), 1000u);
  std::sort(distances.begin(), distances.end());
  std::printf("%zu cells; distance to the nearest solid: median %.3f, 95 %% %.3f, 99 %% %.3f, max %.3f m\n",
              distances.size(), distances[distances.size() / 2], distances[distances.size() * 95 / 100],
              distances[distances.size() * 99 / 100], distances.back());
  EXPECT_LE(distances[distances.size() / 2], 0.1);
  EXPECT_LE(distances.back(), 0.4);
}

// The table a robot of scripts/team stalled against (its top's corner at (4.66, 3.69),
// 0.70-0.75 m up, the legs 4-10 cm inside): seen from 1 m, the top's edge is in the layer.
TEST(ObstacleLayerInTheOffice, TheEdgeOfATableTopIsAnObstacle) {
  const sim::VoxelWorld world = office();
  const PlanarPose facing_the_corner{5.2, 2.9, 2.17};
  const RecentObstacles layer = layerFrom(world, facing_the_corner, 10, 1);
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
