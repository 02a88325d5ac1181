// Sensor patterns and the information of trajectories over non-overlapping rays.
#include <gtest/gtest.h>

#include <cmath>

#include "semantic_octomap/morton.h"
#include "ssmi_planner/trajectory_information.h"

namespace roam {
namespace {

TEST(SensorPattern, PinholeRaysThroughPixelCentres) {
  // 4 x 2 rays of a 640 x 480 camera: pixel centres u = 79.5, 239.5, ...; v = 119.5, 359.5.
  const SensorPattern p = SensorPattern::pinhole(640, 480, 500.0, 500.0, 319.5, 239.5, 4, 2, 8.0);
  ASSERT_EQ(p.directions.size(), 8u);
  const Eigen::Vector3d expected = Eigen::Vector3d((79.5 - 319.5) / 500.0, (119.5 - 239.5) / 500.0, 1.0).normalized();
  EXPECT_NEAR((p.directions[0] - expected).norm(), 0.0, 1e-12);
  for (const Eigen::Vector3d& d : p.directions) EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  EXPECT_EQ(p.max_range, 8.0);
  EXPECT_THROW(SensorPattern::pinhole(640, 480, 0.0, 500.0, 319.5, 239.5, 4, 2, 8.0), std::invalid_argument);
  EXPECT_THROW(SensorPattern::pinhole(640, 480, 500.0, 500.0, 319.5, 239.5, 0, 2, 8.0), std::invalid_argument);
}

TEST(SensorPattern, LidarFanAndRings) {
  const SensorPattern fan = SensorPattern::lidar(4, 2 * M_PI, 1, 0.0, 0.0, 20.0);
  ASSERT_EQ(fan.directions.size(), 4u);
  EXPECT_NEAR((fan.directions[1] - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);  // 90 deg, no duplicate at 360
  const SensorPattern partial = SensorPattern::lidar(3, M_PI / 2, 2, -0.2, 0.2, 20.0);
  ASSERT_EQ(partial.directions.size(), 6u);
  EXPECT_NEAR(std::atan2(partial.directions[0].y(), partial.directions[0].x()), -M_PI / 4, 1e-12);
  EXPECT_NEAR(std::asin(partial.directions[5].z()), 0.2, 1e-12);
  // Rotated into the world by the sensor's orientation.
  const Eigen::Isometry3d yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR((fan.worldDirections(yaw90)[0] - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_THROW(SensorPattern::lidar(4, 0.0, 1, 0.0, 0.0, 20.0), std::invalid_argument);
}

SemanticOcTreeOptions options() {
  SemanticOcTreeOptions o;
  o.resolution = 0.2;
  o.palette = ClassPalette({{1, "a", {}}, {2, "b", {}}});
  return o;
}

Eigen::Isometry3d at(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0.5));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

TEST(TrajectoryInformation, NonOverlappingRaysAddUpAndRepeatsCountOnce) {
  SemanticOcTree tree(options());  // all unknown: every ray is informative
  const SensorPattern fan = SensorPattern::lidar(8, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  TrajectoryInformation information(tree, fan);
  const double one = information.evaluate({at(0.1, 0.1, 0.0)});
  EXPECT_EQ(information.raysUsed(), 8u);  // 45 deg apart: disjoint beyond 1 m
  EXPECT_GT(one, 0.0);
  // The same pose twice: its rays overlap the first ones and are skipped.
  EXPECT_NEAR(information.evaluate({at(0.1, 0.1, 0.0), at(0.1, 0.1, 0.0)}), one, 1e-12);
  EXPECT_EQ(information.raysSkipped(), 8u);
  // A far pose sees new space: the information doubles.
  EXPECT_NEAR(information.evaluate({at(0.1, 0.1, 0.0), at(20.1, 0.1, 0.0)}), 2 * one, 1e-9);
}

std::vector<VoxelObservation> freeBlock(const SemanticOcTree& tree) {
  std::vector<VoxelObservation> obs;
  for (int i = -25; i < 25; ++i)
    for (int j = -25; j < 25; ++j)
      for (int k = 0; k < 6; ++k)
        obs.push_back({mortonCode(tree.coordToKey(0.1 + 0.2 * i, 0.1 + 0.2 * j, 0.1 + 0.2 * k)), kFreeClassId, false, {}});
  return obs;
}

TEST(TrajectoryInformation, UnknownRaysCarryMoreThanKnownFreeOnes) {
  SemanticOcTree known(options()), unknown(options());  // OcTree's default clamps
  for (int round = 0; round < 6; ++round) {
    std::vector<VoxelObservation> obs = freeBlock(known);
    known.integrateObservations(obs);
  }
  const SensorPattern fan = SensorPattern::lidar(8, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  TrajectoryInformation a(known, fan), b(unknown, fan);
  EXPECT_LT(a.evaluate({at(0.1, 0.1, 0.0)}), b.evaluate({at(0.1, 0.1, 0.0)}));
}

TEST(TrajectoryInformation, CertainSpaceIsWorthLessAndFsmiIgnoresClasses) {
  // Free space observed often enough to be nearly certain (a clamp that allows it:
  // at OcTree's 0.1192 a long ray through free space still carries much information).
  SemanticOcTreeOptions certain = options();
  certain.sensor_model.clamp_min = logit(0.001);
  SemanticOcTree tree(certain);
  const std::vector<VoxelObservation> obs = freeBlock(tree);
  for (int round = 0; round < 20; ++round) {
    std::vector<VoxelObservation> again = obs;
    tree.integrateObservations(again);
  }
  const SensorPattern fan = SensorPattern::lidar(8, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  TrajectoryInformation known(tree, fan);
  SemanticOcTree empty(options());
  TrajectoryInformation unknown(empty, fan);
  EXPECT_LT(known.evaluate({at(0.1, 0.1, 0.0)}), 0.1 * unknown.evaluate({at(0.1, 0.1, 0.0)}));

  TrajectoryInformationOptions fsmi;
  fsmi.objective = rayObjectiveFromString("fsmi");
  TrajectoryInformation binary(empty, fan, fsmi);
  const double b = binary.evaluate({at(0.1, 0.1, 0.0)});
  EXPECT_GT(b, 0.0);
  EXPECT_LT(b, unknown.evaluate({at(0.1, 0.1, 0.0)}));  // occupancy alone is less uncertain than class
  EXPECT_THROW(rayObjectiveFromString("frontier"), std::invalid_argument);
}

}  // namespace
}  // namespace roam
